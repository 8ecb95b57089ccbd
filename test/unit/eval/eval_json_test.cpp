#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "rvio/eval/json.h"
#include "rvio/eval/run_metrics.h"
#include "support/metrics_json_keys.h"

using namespace rvio::eval;
using rvio::test_support::kConfigurationMetricKeys;
using rvio::test_support::kRunMetricKeys;

namespace {
std::string parseError(const std::string& text) {
  try {
    Json::parse(text, "t.json");
  } catch (const JsonError& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST(Json, ValuesRoundTripExactly) {
  Json j = Json::object();
  j.set("pi", M_PI);
  j.set("tiny", 1e-300);
  j.set("third", 1.0 / 3.0);
  j.set("neg", -0.125);
  j.set("int", 42);
  j.set("text", "quote \" backslash \\ tab \t newline \n ctrl \x01 utf-8 ×");
  j.set("flag", true);
  j.set("none", nullptr);
  Json arr = Json::array();
  arr.push(1);
  arr.push(Json::object());
  arr.push(Json::array());
  j.set("list", arr);
  for (int indent : {0, 2}) {
    const Json back = Json::parse(j.dump(indent));
    EXPECT_TRUE(back == j) << j.dump(indent);
    EXPECT_EQ(back.find("pi")->asNumber(), M_PI);
    EXPECT_EQ(back.find("third")->asNumber(), 1.0 / 3.0);
  }
  EXPECT_EQ(Json(0.1).dump(), "0.1");  // shortest form, not 0.10000000000000001
  EXPECT_EQ(Json(std::nan("")).dump(), "null");
  EXPECT_EQ(Json::parse("\"\\u00d7\\ud83d\\ude00\"").asString(), "×\xF0\x9F\x98\x80");
  const Json keep_order = Json::parse("{\"b\": 1, \"a\": 2}");
  EXPECT_EQ(keep_order.members()[0].first, "b");
}

TEST(Json, MalformedInputNamesLineAndColumn) {
  EXPECT_EQ(parseError("{\n  \"a\": 1,\n  \"b\" 2\n}"), "t.json:3:7: expected ':' after a key");
  EXPECT_EQ(parseError("[1, 2,]"), "t.json:1:7: unexpected character ']', expected a value");
  EXPECT_EQ(parseError("{\"a\": 1, \"a\": 2}"), "t.json:1:10: duplicate key \"a\"");
  EXPECT_EQ(parseError("01"), "t.json:1:2: unexpected text after the JSON value");
  EXPECT_EQ(parseError("1."), "t.json:1:3: malformed number: digits expected after '.'");
  EXPECT_EQ(parseError("\"abc"), "t.json:1:5: unterminated string");
  EXPECT_EQ(parseError("NaN"), "t.json:1:1: unexpected character 'N', expected a value");
  EXPECT_EQ(parseError(""), "t.json:1:1: unexpected end of input, expected a value");
  EXPECT_EQ(parseError("1e999"), "t.json:1:1: number out of range");
  EXPECT_THROW(Json(1.0).asString(), JsonError);
}

TEST(RunMetricsJson, RoundTripThroughAFile) {
  RunMetrics m;
  m.scenario = "forest1";
  m.length_m = 190.25;
  m.duration_s = 61.5;
  m.real_time_factor = 1.375;
  m.drift_variant = "return_to_start";
  ConfigurationMetrics ok;
  ok.name = "radvio";
  ok.ape_m = 0.744;
  ok.rpe10_m = 0.068;
  ok.rpe10_all_pairs_m = 0.07;
  ok.drift_cm_per_m = 0.311;
  ok.return_to_start_cm_per_m = 0.2;
  ok.ms_per_image = 4.5;
  ok.ms_per_radar_scan = 0.25;
  ok.ape = ErrorStats{0.744, 0.6, 0.55, 0.2, 0.0, 1.9, 105.3, 1901};
  ConfigurationMetrics bad;
  bad.name = "vio";
  bad.failed = true;
  bad.failure_reason = "diverged: position error 120.0 m > bound 95.0 m at t=30.000 s";
  m.configurations = {ok, bad};

  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/metrics_roundtrip.json";
  writeRunMetrics(path, m);
  const RunMetrics r = readRunMetrics(path);
  EXPECT_TRUE(toJson(r) == toJson(m)) << toJson(r).dump();
  ASSERT_EQ(r.configurations.size(), 2u);
  EXPECT_EQ(r.configurations[0].name, "radvio");
  EXPECT_EQ(*r.find("radvio")->ape_m, 0.744);
  EXPECT_EQ(r.find("radvio")->ape->count, 1901u);
  EXPECT_FALSE(r.find("radvio")->rpe10.has_value());
  EXPECT_TRUE(r.find("vio")->failed);
  EXPECT_EQ(r.find("vio")->failure_reason, bad.failure_reason);
  EXPECT_FALSE(r.find("vio")->ape_m.has_value());  // written as null
  EXPECT_EQ(r.drift_variant, "return_to_start");

  // the file carries the field names
  const Json j = toJson(m);
  const Json& c = *j.find("configurations")->find("vio");
  EXPECT_EQ(c.find("status")->asString(), "failed");
  for (const char* key : kConfigurationMetricKeys) EXPECT_TRUE(c.find(key)) << key;
  for (const char* key : kRunMetricKeys) EXPECT_TRUE(j.find(key)) << key;
}

TEST(RunMetricsJson, BadFieldsAreNamed) {
  const auto error = [](const std::string& text) {
    try {
      runMetricsFromJson(Json::parse(text), "m.json");
    } catch (const JsonError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string run =
      "\"scenario\": \"s\", \"length_m\": 1, \"duration_s\": 2, "
      "\"real_time_factor\": null, ";
  EXPECT_EQ(error("{\"configurations\": {}}"), "m.json: 'scenario' is required");
  EXPECT_EQ(error("{\"scenario\": \"s\", \"length_m\": \"long\", \"configurations\": {}}"),
            "m.json: 'length_m' must be a number or null, got a string");
  EXPECT_EQ(error("{" + run + "\"configurations\": {\"rio\": {\"status\": \"meh\"}}}"),
            "m.json: 'configurations.rio.status' must be \"ok\" or \"failed\", got \"meh\"");
  EXPECT_EQ(error("{" + run.substr(0, run.size() - 2) + "}"),
            "m.json: 'configurations' is required");
  EXPECT_THROW(readRunMetrics(std::string(RVIO_TEST_TMP_DIR) + "/no/such/metrics.json"),
               std::runtime_error);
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
  const auto without = [](const Json& object, const std::string& key) {
    Json out = Json::object();
    for (const auto& [k, v] : object.members()) {
      if (k != key) out.set(k, v);
    }
    return out;
  };
  for (const char* key : kRunMetricKeys) {
    try {
      runMetricsFromJson(without(full, key), "m.json");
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
    Json configs = Json::object();
    configs.set("radvio", without(*full.find("configurations")->find("radvio"), key));
    Json doc = without(full, "configurations");
    doc.set("configurations", configs);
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

TEST(Json, MutatedInputOnlyEverThrowsJsonError) {
  // single-byte mutations, truncations and deep nesting of a valid document: never a crash or
  // another exception type
  const std::string doc =
      "{\"a\": [1, -2.5e-3, true, null, \"x\\u00e9\\n\"], \"b\": {\"c\": {}}, \"d\": \"\"}";
  const std::string alphabet = "{}[]\",:0-.eE+\\u nt";
  int parsed = 0, rejected = 0;
  for (size_t i = 0; i < doc.size(); ++i) {
    for (const char c : alphabet) {
      std::string m = doc;
      m[i] = c;
      for (const std::string& text : {m, doc.substr(0, i)}) {
        try {
          Json::parse(text);
          ++parsed;
        } catch (const JsonError&) {
          ++rejected;
        }
      }
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(rejected, 0);
  EXPECT_THROW(Json::parse(std::string(100000, '[')), JsonError);
}
