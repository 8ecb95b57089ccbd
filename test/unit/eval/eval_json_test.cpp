// metrics.json written and read (run_metrics.h) through nlohmann::ordered_json (json_io.h): the
// bytes of the file, the round trip, and a clear JsonError naming the file (and the key) for every
// bad input: malformed, wrong types, truncated, duplicate keys, nesting too deep.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "rvio/eval/json_io.h"
#include "rvio/eval/run_metrics.h"
#include "support/files.h"
#include "support/metrics_json_keys.h"

using namespace rvio::eval;
using rvio::test_support::kConfigurationMetricKeys;
using rvio::test_support::kRunMetricKeys;
using rvio::test_support::readFile;
using Json = nlohmann::ordered_json;

namespace {

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR);

std::string parseError(const std::string& text) {
  try {
    parseJson(text, "t.json");
  } catch (const JsonError& e) {
    return e.what();
  }
  return "accepted";
}

/// The error of reading `text` as metrics.json "m.json" ("accepted" if none).
std::string metricsError(const std::string& text) {
  try {
    runMetricsFromJson(parseJson(text, "m.json"), "m.json");
  } catch (const JsonError& e) {
    return e.what();
  }
  return "accepted";
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

/// A run with every kind of field: numbers of each written form, a null, a failure reason that
/// needs escaping, rejection and fault counters.
RunMetrics sampleRun() {
  RunMetrics m;
  m.scenario = "forest1 \"quoted\" ×";
  m.length_m = 190.25;
  m.duration_s = 14.0;
  m.drift_variant = "return_to_start";
  ConfigurationMetrics ok;
  ok.name = "radvio";
  ok.ape_m = 0.744;
  ok.rpe10_m = 1.0 / 3.0;
  ok.rpe10_all_pairs_m = std::nan("");
  ok.drift_cm_per_m = 1e-05;
  ok.return_to_start_cm_per_m = 0.0001;
  ok.ms_per_image = 4.5;
  ok.ms_per_radar_scan = 1e21;
  ok.ape = ErrorStats{0.744, 0.6, 0.55, 0.2, 0.0, 1.9, 105.3, 1901};
  ok.rejected = {{"imu_duplicate", 3}, {"images_black", 0}, {"radar_empty", 120000}};
  ConfigurationMetrics bad;
  bad.name = "vio";
  bad.failed = true;
  bad.failure_reason = "diverged:\tposition error 120.0 m > bound\n";
  m.configurations = {ok, bad};
  m.faults = {{"dropped_imu", 12}};
  return m;
}

}  // namespace

// The bytes the hand-written writer produced before nlohmann-json (the same key order, layout and
// number forms), so run folders written before and after compare equal.
TEST(RunMetricsJson, FileBytesAreTheFormOfBefore) {
  const std::string path = kTmp + "/metrics_bytes.json";
  writeRunMetrics(path, sampleRun());
  EXPECT_EQ(readFile(path), R"({
  "scenario": "forest1 \"quoted\" ×",
  "length_m": 190.25,
  "duration_s": 14,
  "real_time_factor": null,
  "drift_variant": "return_to_start",
  "configurations": {
    "radvio": {
      "status": "ok",
      "ape_m": 0.744,
      "rpe10_m": 0.3333333333333333,
      "rpe10_all_pairs_m": null,
      "drift_cm_per_m": 1e-05,
      "return_to_start_cm_per_m": 1e-04,
      "ms_per_image": 4.5,
      "ms_per_radar_scan": 1e+21,
      "ape": {
        "rmse": 0.744,
        "mean": 0.6,
        "median": 0.55,
        "std": 0.2,
        "min": 0,
        "max": 1.9,
        "sse": 105.3,
        "count": 1901
      },
      "rpe10": null,
      "rpe10_all_pairs": null,
      "rejected": {
        "images_black": 0,
        "imu_duplicate": 3,
        "radar_empty": 120000
      }
    },
    "vio": {
      "status": "failed",
      "reason": "diverged:\tposition error 120.0 m > bound\n",
      "ape_m": null,
      "rpe10_m": null,
      "rpe10_all_pairs_m": null,
      "drift_cm_per_m": null,
      "return_to_start_cm_per_m": null,
      "ms_per_image": null,
      "ms_per_radar_scan": null,
      "ape": null,
      "rpe10": null,
      "rpe10_all_pairs": null
    }
  },
  "faults": {
    "dropped_imu": 12
  }
}
)");
}

TEST(JsonIo, NumbersAndStringsAreWrittenAsBefore) {
  EXPECT_EQ(dumpJson(0.1), "0.1");  // shortest form, not 0.10000000000000001
  EXPECT_EQ(dumpJson(14.0), "14");  // nlohmann alone writes 14.0
  EXPECT_EQ(dumpJson(-0.125), "-0.125");
  EXPECT_EQ(dumpJson(1e-300), "1e-300");
  EXPECT_EQ(dumpJson(std::nan("")), "null");  // JSON has no NaN
  EXPECT_EQ(dumpJson(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(dumpJson(int64_t{-42}), "-42");
  EXPECT_EQ(dumpJson(uint64_t{18446744073709551615u}), "18446744073709551615");
  EXPECT_EQ(dumpJson("quote \" backslash \\ tab \t newline \n ctrl \x01 utf-8 ×"),
            R"("quote \" backslash \\ tab \t newline \n ctrl \u0001 utf-8 ×")");
  EXPECT_EQ(dumpJson("bad utf-8 \xff"), "\"bad utf-8 \xEF\xBF\xBD\"");  // U+FFFD, never a throw
  EXPECT_EQ(dumpJson(Json::object()), "{}");
  EXPECT_EQ(dumpJson(Json::array()), "[]");
  EXPECT_EQ(dumpJson(Json::parse(R"({"a": [1, {"b": true}], "c": null})")),
            "{\n  \"a\": [\n    1,\n    {\n      \"b\": true\n    }\n  ],\n  \"c\": null\n}");
}

TEST(JsonIo, ValuesRoundTripExactly) {
  Json j = Json::object();
  j["pi"] = M_PI;
  j["tiny"] = 1e-300;
  j["third"] = 1.0 / 3.0;
  j["big"] = 1e21;
  j["text"] = "quote \" backslash \\ tab \t newline \n ctrl \x01 utf-8 ×";
  j["list"] = Json::array({1, Json::object(), Json::array(), false, nullptr});
  const Json back = parseJson(dumpJson(j), "t.json");
  EXPECT_EQ(back, j) << dumpJson(j);
  EXPECT_EQ(back["pi"].get<double>(), M_PI);
  EXPECT_EQ(back["third"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(parseJson(R"("\u00d7\ud83d\ude00")", "t.json").get<std::string>(), "×\xF0\x9F\x98\x80");
  EXPECT_EQ(parseJson(R"({"b": 1, "a": 2})", "t.json").begin().key(), "b");  // order kept
}

TEST(JsonIo, MalformedInputNamesFileLineAndColumn) {
  EXPECT_EQ(parseError("{\n  \"a\": 1,\n  \"b\" 2\n}"),
            "t.json:3:7: syntax error while parsing object separator - unexpected number literal; "
            "expected ':'");
  // the place of the offending character, then nlohmann's description
  const std::vector<std::pair<std::string, std::string>> located = {
      {"[1, 2,]", "t.json:1:7: "},
      {"01", "t.json:1:2: "},
      {"1.", "t.json:1:3: "},
      {"\"abc", "t.json:1:5: "},
      {"NaN", "t.json:1:1: "},
      {"", "t.json:1:1: "},
      {"[1 2]", "t.json:1:4: "},
      {"{\"a\": 1}\n  x", "t.json:2:3: "},
      {"\"\\ud800\"", "t.json:1:8: "},    // a lone surrogate
      {"\"tab\there\"", "t.json:1:5: "},  // an unescaped control character
      {"\"\xff\"", "t.json:1:2: "},       // not UTF-8
      {"// comment\n1", "t.json:1:1: "},  // no comments
  };
  for (const auto& [text, where] : located) {
    EXPECT_TRUE(startsWith(parseError(text), where)) << text << ": " << parseError(text);
  }
  EXPECT_EQ(parseError("\"abc"),
            "t.json:1:5: syntax error while parsing value - invalid string: missing closing quote; "
            "last read: '\"abc'");
  EXPECT_EQ(parseError("1e999"), "t.json: number overflow parsing '1e999'");
  EXPECT_EQ(parseError("{\"a\": 1, \"a\": 2}"), "t.json: duplicate key 'a'");
  EXPECT_EQ(parseError(R"({"c": {"rio": 1, "x": [0, {"k": 1, "k": 2}]}})"),
            "t.json: duplicate key 'c.x[1].k'");
  EXPECT_EQ(parseError(R"({"c": {"rio": {}, "rio": {}}})"), "t.json: duplicate key 'c.rio'");
}

TEST(JsonIo, DeepNestingIsRefusedNotACrash) {
  const auto nested = [](int levels) {
    return std::string(static_cast<size_t>(levels), '[') +
           std::string(static_cast<size_t>(levels), ']');
  };
  EXPECT_EQ(parseError(nested(kMaxJsonDepth)), "accepted");
  EXPECT_EQ(parseError(nested(kMaxJsonDepth + 1)), "t.json: nesting deeper than 200 levels");
  EXPECT_EQ(parseError(std::string(100000, '[')), "t.json: nesting deeper than 200 levels");
  std::string objects;
  for (int k = 0; k < 100000; ++k) objects += "{\"a\":";
  EXPECT_EQ(parseError(objects), "t.json: nesting deeper than 200 levels");
  // through the metrics reader, naming the file
  const std::string path = kTmp + "/metrics_deep.json";
  std::ofstream(path) << "{\"scenario\": " << std::string(100000, '[');
  try {
    readRunMetrics(path);
    ADD_FAILURE() << "accepted";
  } catch (const JsonError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": nesting deeper than 200 levels");
  }
}

TEST(JsonIo, ManyKeysParseInLinearTime) {
  // ordered_json's own insertion looks every key up among those before it: 100 000 keys took 9 s
  // (docs/results/2026-12-24-fuzzing.md). Four times the keys must take about four times as long,
  // not sixteen: the best of three runs each, so that the machine's load cancels out.
  const auto object = [](int keys) {
    std::string text = "{";
    for (int k = 0; k < keys; ++k) text += (k ? ",\"k" : "\"k") + std::to_string(k) + "\": 1";
    return text + "}";
  };
  const auto best_seconds = [](const std::string& text) {
    double best = 1e9;
    for (int run = 0; run < 3; ++run) {
      const auto start = std::chrono::steady_clock::now();
      const Json j = parseJson(text, "t.json");
      best = std::min(
          best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
  };
  const std::string small = object(50000), large = object(200000);
  const double ratio = best_seconds(large) / best_seconds(small);
  EXPECT_LT(ratio, 10.0) << "200 000 keys take " << ratio << " times as long as 50 000";
  const Json j = parseJson(large, "t.json");
  EXPECT_EQ(j.size(), 200000u);
  EXPECT_EQ(j.begin().key(), "k0");  // order kept
  EXPECT_EQ((--j.end()).key(), "k199999");
  EXPECT_EQ(parseError(large.substr(0, large.size() - 1) + ",\"k7\": 2}"),
            "t.json: duplicate key 'k7'");
}

TEST(RunMetricsJson, ADirectoryOrADeviceIsNamedNotRead) {
  const std::string dir = kTmp + "/a_dir_metrics.json";
  std::filesystem::create_directories(dir);
  for (const auto& [path, problem] :
       {std::pair<std::string, std::string>{dir, "is a directory, not a file"},
        {"/dev/zero", "is not a regular file (a device, FIFO or socket)"}}) {
    try {
      readRunMetrics(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), path + ": " + problem);
    }
  }
}

TEST(RunMetricsJson, RoundTripThroughAFile) {
  RunMetrics m = sampleRun();
  m.configurations[0].rpe10_all_pairs_m = 0.07;
  m.configurations[0].ms_per_radar_scan = 0.25;
  const std::string path = kTmp + "/metrics_roundtrip.json";
  writeRunMetrics(path, m);
  const RunMetrics r = readRunMetrics(path);
  EXPECT_EQ(toJson(r), toJson(m)) << dumpJson(toJson(r));
  ASSERT_EQ(r.configurations.size(), 2u);
  EXPECT_EQ(r.configurations[0].name, "radvio");
  EXPECT_EQ(r.scenario, m.scenario);
  EXPECT_EQ(*r.find("radvio")->ape_m, 0.744);
  EXPECT_EQ(*r.find("radvio")->rpe10_m, 1.0 / 3.0);
  EXPECT_EQ(*r.find("radvio")->ms_per_radar_scan, 0.25);
  EXPECT_EQ(r.find("radvio")->ape->count, 1901u);
  EXPECT_EQ(r.find("radvio")->rejected, m.configurations[0].rejected);
  EXPECT_FALSE(r.find("radvio")->rpe10.has_value());
  EXPECT_TRUE(r.find("vio")->failed);
  EXPECT_EQ(r.find("vio")->failure_reason, m.configurations[1].failure_reason);
  EXPECT_FALSE(r.find("vio")->ape_m.has_value());  // written as null
  EXPECT_FALSE(r.real_time_factor.has_value());
  EXPECT_EQ(r.drift_variant, "return_to_start");
  EXPECT_EQ(r.faults, m.faults);
  // written again, the same bytes
  const std::string again = kTmp + "/metrics_roundtrip2.json";
  writeRunMetrics(again, r);
  EXPECT_EQ(readFile(again), readFile(path));

  // the file carries the issue's field names
  const Json j = toJson(m);
  const Json& c = j["configurations"]["vio"];
  EXPECT_EQ(c["status"], "failed");
  for (const char* key : kConfigurationMetricKeys) EXPECT_TRUE(c.contains(key)) << key;
  for (const char* key : kRunMetricKeys) EXPECT_TRUE(j.contains(key)) << key;
}

// Counters written as numbers of any form by older files ("1e+05", "3.0") still read.
TEST(RunMetricsJson, CountsInAnyNumberFormRead) {
  const RunMetrics m = runMetricsFromJson(
      parseJson(R"({"scenario": "s", "length_m": 1, "duration_s": 2, "real_time_factor": null,
                    "configurations": {}, "faults": {"a": 1e+05, "b": 3.0, "c": 7}})",
                "m.json"),
      "m.json");
  EXPECT_EQ(m.faults, (std::map<std::string, int64_t>{{"a", 100000}, {"b", 3}, {"c", 7}}));
}

TEST(RunMetricsJson, BadFieldsAreNamed) {
  const std::string run =
      "\"scenario\": \"s\", \"length_m\": 1, \"duration_s\": 2, "
      "\"real_time_factor\": null, ";
  const std::string config_ok =
      "\"status\": \"ok\", \"ape_m\": 1, \"rpe10_m\": 1, \"rpe10_all_pairs_m\": 1, "
      "\"drift_cm_per_m\": 1, \"return_to_start_cm_per_m\": 1, \"ms_per_image\": 1, "
      "\"ms_per_radar_scan\": 1";
  const auto withConfig = [&](const std::string& extra) {
    return "{" + run + "\"configurations\": {\"rio\": {" + config_ok + extra + "}}}";
  };
  ASSERT_EQ(metricsError(withConfig("")), "accepted");
  EXPECT_EQ(metricsError("{\"configurations\": {}}"), "m.json: 'scenario' is required");
  EXPECT_EQ(metricsError("[]"), "m.json: document must be an object, got an array");
  EXPECT_EQ(metricsError("{\"scenario\": 3, \"configurations\": {}}"),
            "m.json: 'scenario' must be a string, got a number");
  EXPECT_EQ(metricsError("{\"scenario\": \"s\", \"length_m\": \"long\", \"configurations\": {}}"),
            "m.json: 'length_m' must be a number or null, got a string");
  EXPECT_EQ(metricsError("{\"scenario\": \"s\", \"length_m\": true, \"configurations\": {}}"),
            "m.json: 'length_m' must be a number or null, got a boolean");
  EXPECT_EQ(metricsError("{" + run + "\"configurations\": {\"rio\": {\"status\": \"meh\"}}}"),
            "m.json: 'configurations.rio.status' must be \"ok\" or \"failed\", got \"meh\"");
  EXPECT_EQ(metricsError("{" + run + "\"configurations\": {\"rio\": {\"status\": 1}}}"),
            "m.json: 'configurations.rio.status' must be a string, got a number");
  EXPECT_EQ(metricsError("{" + run + "\"configurations\": {\"rio\": []}}"),
            "m.json: 'configurations.rio' must be an object, got an array");
  EXPECT_EQ(metricsError("{" + run + "\"configurations\": []}"),
            "m.json: 'configurations' must be an object, got an array");
  EXPECT_EQ(metricsError("{" + run.substr(0, run.size() - 2) + "}"),
            "m.json: 'configurations' is required");
  EXPECT_EQ(metricsError("{" + run + "\"drift_variant\": \"x\", \"configurations\": {}}"),
            "m.json: 'drift_variant' must be \"final\" or \"return_to_start\", got \"x\"");
  EXPECT_EQ(metricsError(withConfig(", \"ape\": 2")),
            "m.json: 'configurations.rio.ape' must be an object, got a number");
  EXPECT_EQ(metricsError(withConfig(", \"ape\": {\"rmse\": 1}")),
            "m.json: 'configurations.rio.ape.mean' is required");
  EXPECT_EQ(metricsError(withConfig(", \"rejected\": {\"imu_duplicate\": -1}")),
            "m.json: 'configurations.rio.rejected.imu_duplicate' must be a whole number >= 0");
  EXPECT_EQ(metricsError(withConfig(", \"rejected\": {\"imu_duplicate\": 1.5}")),
            "m.json: 'configurations.rio.rejected.imu_duplicate' must be a whole number >= 0");
  EXPECT_EQ(metricsError(withConfig(", \"rejected\": {\"imu_duplicate\": \"3\"}")),
            "m.json: 'configurations.rio.rejected.imu_duplicate' must be a number or null, got a "
            "string");
  EXPECT_EQ(metricsError("{" + run + "\"configurations\": {}, \"faults\": {\"x\": 1e300}}"),
            "m.json: 'faults.x' must be a whole number >= 0");
  EXPECT_EQ(metricsError("{" + run + "\"configurations\": {}, \"faults\": 3}"),
            "m.json: 'faults' must be an object, got a number");
  // a duplicate configuration would silently hide one of them
  EXPECT_EQ(metricsError("{" + run + "\"configurations\": {\"rio\": {}, \"rio\": {}}}"),
            "m.json: duplicate key 'configurations.rio'");
  EXPECT_THROW(readRunMetrics(kTmp + "/no/such/metrics.json"), std::runtime_error);
}

// Scoring reads metrics.json: a key that is missing is an error naming it, never a silent null.
TEST(RunMetricsJson, EveryRequiredKeyMissingIsAnError) {
  RunMetrics m;
  m.scenario = "s";
  m.length_m = 10.0;
  ConfigurationMetrics c;
  c.name = "radvio";
  c.ape_m = 0.5;
  m.configurations = {c};
  const Json full = toJson(m);
  ASSERT_NO_THROW(runMetricsFromJson(full, "m.json"));
  for (const char* key : kRunMetricKeys) {
    Json doc = full;
    doc.erase(key);
    try {
      runMetricsFromJson(doc, "m.json");
      ADD_FAILURE() << key << " missing was accepted";
    } catch (const JsonError& e) {
      EXPECT_EQ(std::string(e.what()),
                "m.json: '" + std::string(key) + "' is required (null when it cannot be computed)");
    }
  }
  std::vector<std::string> config_keys = {"status"};
  config_keys.insert(
      config_keys.end(), std::begin(kConfigurationMetricKeys), std::end(kConfigurationMetricKeys));
  for (const std::string& key : config_keys) {
    Json doc = full;
    doc["configurations"]["radvio"].erase(key);
    try {
      runMetricsFromJson(doc, "m.json");
      ADD_FAILURE() << key << " missing was accepted";
    } catch (const JsonError& e) {
      EXPECT_NE(std::string(e.what()).find("'configurations.radvio." + key + "' is required"),
                std::string::npos)
          << e.what();
    }
  }
}

// A metrics.json cut short (a full disk, a killed run) is a JsonError naming the file: cut every
// 7 bytes, and at each of the last 20.
TEST(RunMetricsJson, TruncatedFileNamesTheFile) {
  const std::string full_path = kTmp + "/metrics_full.json", path = kTmp + "/metrics_cut.json";
  writeRunMetrics(full_path, sampleRun());
  const std::string text = readFile(full_path);
  ASSERT_EQ(text.substr(text.size() - 2), "}\n");
  for (size_t n = 0; n + 1 < text.size(); n += (n + 20 < text.size() ? 7 : 1)) {
    std::ofstream(path, std::ios::binary) << text.substr(0, n);
    try {
      readRunMetrics(path);
      ADD_FAILURE() << "a file cut at byte " << n << " was accepted";
    } catch (const JsonError& e) {
      EXPECT_TRUE(startsWith(e.what(), path + ":")) << e.what();
    }
  }
}

TEST(RunMetricsJson, MutatedInputOnlyEverThrowsJsonError) {
  // single-byte mutations and truncations of a valid metrics.json: never a crash or another
  // exception type (a library type_error, say), from the parser or the metrics reader
  const std::string path = kTmp + "/metrics_mutated.json";
  writeRunMetrics(path, sampleRun());
  const std::string doc = readFile(path);
  const std::string alphabet = "{}[]\",:0-.eE+\\u nt";
  int read = 0, rejected = 0;
  for (size_t i = 0; i < doc.size(); i += 3) {
    for (const char c : alphabet) {
      std::string m = doc;
      m[i] = c;
      for (const std::string& text : {m, doc.substr(0, i)}) {
        try {
          runMetricsFromJson(parseJson(text, "m.json"), "m.json");
          ++read;
        } catch (const JsonError&) {
          ++rejected;
        }
      }
    }
  }
  EXPECT_GT(read, 0);
  EXPECT_GT(rejected, 0);
}
