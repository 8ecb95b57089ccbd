// `radvio run`, `record` and `replay` end to end on a short flight: the run folder and a
// well-formed metrics.json; replay of the recording equals the live run byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rvio/eval/process.h"
#include "support/files.h"
#include "support/radvio_process.h"
#include "rvio/eval/run_metrics.h"
#include "rvio/sim/dataset.h"

namespace {

using rvio::test_support::radvio;
using rvio::test_support::readFile;

namespace fs = std::filesystem;
const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/pipeline_run";
const std::string kScenario = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/pipeline_short.yaml";
const std::string kConfigs = "imu,rio,vio,radvio,rrxio";



TEST(PipelineRun, RunWritesAWellFormedRunFolder) {
  fs::remove_all(kTmp + "/run");
  fs::create_directories(kTmp);
  const auto r = radvio({"run", kScenario, "--out", kTmp + "/run", "--configs", kConfigs,
                         "--progress", kTmp + "/progress.txt", "--check"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string dir = kTmp + "/run/pipeline_short";
  for (const char* f : {"groundtruth.tum", "imu.tum", "metrics.json", "figures/xy.png"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f << "\n" << r.output;
  }
  const rvio::eval::RunMetrics m = rvio::eval::readRunMetrics(dir + "/metrics.json");
  EXPECT_EQ(m.scenario, "pipeline_short");
  ASSERT_EQ(m.configurations.size(), 5u);
  for (const auto& c : m.configurations) {
    EXPECT_TRUE(!c.failed || !c.failure_reason.empty()) << c.name;  // a failure says why
  }
  const auto* imu = m.find("imu");
  ASSERT_TRUE(imu && !imu->failed);
  ASSERT_TRUE(imu->ape_m);
  EXPECT_NEAR(*m.duration_s, 8.0, 1e-6);
  ASSERT_TRUE(m.length_m && m.real_time_factor);
  EXPECT_GT(*m.length_m, 5.0);
  EXPECT_GT(*m.real_time_factor, 0.0);
  double sim_s = 0, total_s = 0, wall_s = 0;
  std::ifstream(kTmp + "/progress.txt") >> sim_s >> total_s >> wall_s;
  EXPECT_NEAR(sim_s, 8.0, 1e-6);
  EXPECT_NEAR(total_s, 8.0, 1e-6);
}

TEST(PipelineRun, ReplayOfTheRecordingEqualsTheLiveRun) {
  fs::remove_all(kTmp + "/live");
  fs::remove_all(kTmp + "/replay");
  const std::string data = kTmp + "/dataset";
  auto r = radvio({"run", kScenario, "--out", kTmp + "/live", "--configs", kConfigs, "--seed", "11",
                   "--no-figures"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = radvio({"record", kScenario, "--out", data, "--seed", "11"});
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
