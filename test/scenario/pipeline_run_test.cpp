// `radvio run`, `record` and `replay` end to end on a short flight: the run folder and a
// well-formed metrics.json; replay of the recording equals the live run byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rvio/eval/json_io.h"
#include "rvio/process/process.h"
#include "rvio/eval/run_metrics.h"
#include "rvio/eval/trajectory.h"
#include "rvio/sim/stream/dataset.h"
#include "support/files.h"
#include "support/metrics_json_keys.h"
#include "support/radvio_process.h"

namespace {

using rvio::test_support::radvio;
using rvio::test_support::readFile;

namespace fs = std::filesystem;
const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/pipeline_run";
const std::string kScenario = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/pipeline_short.yaml";
const std::string kConfigs = "imu,rio,vio,radvio,rrxio";

// The short flight extended to a full loop of the lane for 14 s (~31 m), long enough for every
// metric, consecutive 10 m RPE included (it needs ≥ 20 m), to be computed.
std::string writeLoopScenario() {
  std::string text = readFile(kScenario);
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("pipeline_short.yaml: no '" + from + "'");
    text.replace(at, from.size(), to);
  };
  replace("name: pipeline_short", "name: pipeline_loop");
  replace("duration_s: 8", "duration_s: 14");
  replace("[-8, 0, 1.5]]",
          "[-8, 0, 1.5], [-5.66, -3.54, 1.6], [0, -5, 1.7], [5.66, -3.54, 1.6], "
          "[8, 0, 1.5]]");
  const std::string path = kTmp + "/pipeline_loop.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(PipelineRun, RunWritesAWellFormedRunFolder) {
  using Json = nlohmann::ordered_json;
  fs::remove_all(kTmp + "/run");
  fs::create_directories(kTmp);
  const auto r = radvio({"run",
                         writeLoopScenario(),
                         "--out",
                         kTmp + "/run",
                         "--configs",
                         kConfigs,
                         "--progress",
                         kTmp + "/progress.txt",
                         "--check"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string dir = kTmp + "/run/pipeline_loop";
  for (const char* f : {"groundtruth.tum", "imu.tum", "metrics.json", "figures/xy.png"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f << "\n" << r.output;
  }

  // every key of metrics.json present, and a finite number where the run is ok (the raw file: the
  // reader's view could hide a missing key)
  const Json j = rvio::eval::parseJson(readFile(dir + "/metrics.json"), "metrics.json");
  const auto finiteNumber = [](const Json& object, const char* key) {
    return object.contains(key) && object[key].is_number() &&
           std::isfinite(object[key].get<double>());
  };
  for (const char* key : rvio::test_support::kRunMetricKeys) {
    EXPECT_TRUE(finiteNumber(j, key)) << key;
  }
  ASSERT_TRUE(j.contains("configurations") && j["configurations"].is_object());
  const Json& configs = j["configurations"];
  ASSERT_EQ(configs.size(), 5u);
  for (const auto& [name, c] : configs.items()) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(c.contains("status") && c["status"].is_string());
    const std::string status = c["status"].get<std::string>();
    // every configuration flies this loop well: a failure here is a regression
    EXPECT_EQ(status, "ok") << c.value("reason", "");
    for (const char* key : rvio::test_support::kConfigurationMetricKeys) {
      ASSERT_TRUE(c.contains(key)) << key << " missing";
      if (status == "ok") {
        EXPECT_TRUE(finiteNumber(c, key)) << key;
      }
    }
    // the ground truth written at exactly the estimate's stamps (what is scored)
    const auto estimate = rvio::eval::readTum(dir + "/" + name + ".tum");
    const auto truth = rvio::eval::readTum(dir + "/groundtruth_at_stamps/" + name + ".tum");
    ASSERT_EQ(truth.size(), estimate.size());
    for (size_t k = 0; k < truth.size(); ++k) ASSERT_EQ(truth[k].t_ns, estimate[k].t_ns) << k;
  }
  const rvio::eval::RunMetrics m = rvio::eval::readRunMetrics(dir + "/metrics.json");
  EXPECT_EQ(m.scenario, "pipeline_loop");
  EXPECT_NEAR(*m.duration_s, 14.0, 1e-6);
  EXPECT_GT(*m.length_m, 25.0);
  EXPECT_GT(*m.real_time_factor, 0.0);
  double sim_s = 0, total_s = 0, wall_s = 0;
  std::ifstream(kTmp + "/progress.txt") >> sim_s >> total_s >> wall_s;
  EXPECT_NEAR(sim_s, 14.0, 1e-6);
  EXPECT_NEAR(total_s, 14.0, 1e-6);

  // scoring from a metrics.json that lost a key is an error naming it, not a "−" in the table
  const std::string text = readFile(dir + "/metrics.json");
  const size_t at = text.find("\"rpe10_m\"");
  ASSERT_NE(at, std::string::npos);
  const std::string broken_dir = kTmp + "/run_missing_key/pipeline_loop";
  fs::create_directories(broken_dir);
  std::ofstream(broken_dir + "/metrics.json")
      << text.substr(0, at) + "\"rpe10_m_renamed\"" + text.substr(at + 9);
  const auto table = radvio({"table", broken_dir, "--out", kTmp + "/table_missing_key"});
  EXPECT_EQ(table.exit_code, 1) << table.output;
  EXPECT_NE(table.output.find("'configurations.imu.rpe10_m' is required"), std::string::npos)
      << table.output;
}

// With the scenario's radar mount prior 2.1° off, as every paper scenario has it: the recording
// carries the prior, so replay needs no option to give the live run's bytes.
TEST(PipelineRun, ReplayOfTheRecordingEqualsTheLiveRun) {
  fs::remove_all(kTmp + "/live");
  fs::remove_all(kTmp + "/replay");
  fs::remove_all(kTmp + "/replay_exact_prior");
  const std::string data = kTmp + "/dataset", scenario = kTmp + "/pipeline_prior.yaml";
  fs::create_directories(kTmp);
  std::ofstream(scenario) << readFile(kScenario)
                          << "estimator: {radar_rotation_prior_error_deg: [1.0, 1.5, -1.0]}\n";
  auto r = radvio({"run", scenario, "--out", kTmp + "/live", "--configs", kConfigs, "--seed", "11",
                   "--no-figures"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rotation error: 2.1° at start"), std::string::npos) << r.output;
  r = radvio({"record", scenario, "--out", data, "--seed", "11"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const rvio::sim::DatasetReader dataset(data);
  EXPECT_EQ(dataset.images(), 160u);     // 20 Hz for 8 s
  EXPECT_EQ(dataset.radarScans(), 80u);  // 10 Hz
  r = radvio({"replay", data, "--out", kTmp + "/replay", "--configs", kConfigs, "--no-figures"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string live = kTmp + "/live/pipeline_short/", replay = kTmp + "/replay/pipeline_short/";
  for (const auto& e : fs::directory_iterator(live)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".tum" && e.path().extension() != ".csv") continue;
    // the results table carries the run's wall-clock real-time factor, like metrics.json
    if (name == "results.csv") continue;
    EXPECT_EQ(readFile(live + name), readFile(replay + name)) << name;
  }
  EXPECT_FALSE(readFile(live + "imu.tum").empty());
  // the command line replaces the recorded prior: the exact mount gives other estimates
  r = radvio({"replay", data, "--out", kTmp + "/replay_exact_prior", "--configs", "radvio",
              "--no-figures", "--radar-prior-error-deg", "0,0,0"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rotation error: 0.0° at start"), std::string::npos) << r.output;
  EXPECT_NE(readFile(live + "radvio.tum"),
            readFile(kTmp + "/replay_exact_prior/pipeline_short/radvio.tum"));
}

}  // namespace

namespace {

TEST(PipelineRun, SuiteFliesScenariosInParallelAndWritesTheTable) {
  const std::string out = kTmp + "/suite";
  fs::remove_all(out);
  fs::create_directories(kTmp);
  // a second scenario: the short one under another name with a shorter flight
  std::string text = readFile(kScenario);
  text.replace(text.find("name: pipeline_short"), 20, "name: pipeline_other");
  text.replace(text.find("duration_s: 8"), 13, "duration_s: 5");
  const std::string other = kTmp + "/pipeline_other.yaml";
  std::ofstream(other) << text;
  const auto r = radvio({"suite", kScenario, other, "--out", out, "--jobs", "2", "--configs",
                         "imu,radvio", "--no-figures"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("pipeline_short: done"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pipeline_other: done"), std::string::npos) << r.output;
  const std::string md = readFile(out + "/results.md"), csv = readFile(out + "/results.csv");
  EXPECT_NE(md.find("pipeline_short"), std::string::npos) << md;
  EXPECT_NE(csv.find("pipeline_other"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out + "/logs/pipeline_short.log"));
  const auto bad = radvio({"suite", kTmp + "/no_such.yaml", "--out", out});
  EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace
