// `radvio replay` end to end on small datasets: the run folder, determinism, and bad datasets
// (clear error naming file and line, non-zero exit, no crash).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rvio/process/process.h"
#include "support/files.h"
#include "support/radvio_process.h"
#include "rvio/eval/run_metrics.h"
#include "support/dataset_fixture.h"

namespace rvio::sim {
namespace {

using rvio::test_support::radvio;
using rvio::test_support::readFile;

namespace fs = std::filesystem;
const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/replay_command";



TEST(ReplayCommand, WritesTheRunFolderAndIsDeterministic) {
  // each test owns a subfolder of kTmp: ctest runs the tests of this file in parallel
  const std::string root = kTmp + "/deterministic";
  const std::string data = root + "/resting";
  fs::remove_all(root);
  test_support::writeRestingDataset(data, 3.0);
  for (const char* out : {"a", "b"}) {
    const auto r = radvio({"replay", data, "--configs", "imu,rio,vio", "--no-figures", "--out",
                           root + "/" + out});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string run = root + "/a/resting";
  for (const char* f : {"groundtruth.tum", "imu.tum", "metrics.json"}) {
    EXPECT_TRUE(fs::exists(run + "/" + f)) << f;
  }
  EXPECT_EQ(readFile(run + "/imu.tum"), readFile(root + "/b/resting/imu.tum"));
  const eval::RunMetrics m = eval::readRunMetrics(run + "/metrics.json");
  ASSERT_EQ(m.configurations.size(), 3u);
  const eval::ConfigurationMetrics* imu = m.find("imu");
  ASSERT_TRUE(imu);
  EXPECT_FALSE(imu->failed) << imu->failure_reason;
  ASSERT_TRUE(imu->ape_m);
  EXPECT_LT(*imu->ape_m, 0.1);  // at rest, dead reckoning stays put (the truth creeps 6 cm)
  const eval::ConfigurationMetrics* rio = m.find("rio");  // a result either way, never a crash
  ASSERT_TRUE(rio);
  EXPECT_TRUE(!rio->failed || !rio->failure_reason.empty());
  EXPECT_NEAR(*m.duration_s, 3.0, 1e-9);
}

// A real recording's ground truth starts later and ends earlier than its sensors: the overlap is
// scored, the summary and metrics.json say what was left out, and every estimate is written.
TEST(ReplayCommand, GroundTruthCoveringLessThanTheEstimatesScoresTheOverlap) {
  const std::string root = kTmp + "/overlap";
  const std::string data = root + "/resting";
  fs::remove_all(root);
  test_support::writeRestingDataset(data, 2.0);
  const std::string gt = data + "/state_groundtruth_estimate0/data.csv";
  std::istringstream rows(readFile(gt));
  std::string line, kept;
  for (int i = 0; std::getline(rows, line); ++i) {
    if (i == 0 || (i > 100 && i < 301)) kept += line + "\n";  // t in (0.5, 1.5) s of 0..2 s
  }
  std::ofstream(gt) << kept;
  const auto r =
      radvio({"replay", data, "--configs", "imu", "--no-figures", "--out", root + "/out"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("scored where the ground truth is: left out"), std::string::npos)
      << r.output;
  const eval::RunMetrics m = eval::readRunMetrics(root + "/out/resting/metrics.json");
  const eval::LeftOut& l = m.find("imu")->left_out;
  EXPECT_GT(l.before, 0);
  EXPECT_GT(l.after, 0);
  EXPECT_NEAR(l.before_s, 0.5, 0.01);
  EXPECT_NEAR(l.after_s, 0.5, 0.01);
  ASSERT_TRUE(m.find("imu")->ape_m);
  const std::string tum = readFile(root + "/out/resting/imu.tum");
  const std::string scored = readFile(root + "/out/resting/groundtruth_at_stamps/imu.tum");
  const auto lines = [](const std::string& text) { return std::count(text.begin(), text.end(), '\n'); };
  EXPECT_EQ(lines(tum) - lines(scored), l.poses())
      << "every estimate kept, only the overlap scored";
}

TEST(ReplayCommand, BadDatasetsAreClearErrors) {
  const std::string data = kTmp + "/bad";
  fs::remove_all(data);
  test_support::writeRestingDataset(data, 0.5);
  {
    std::ofstream(data + "/imu0/data.csv", std::ios::app) << "1,2,3\n";
  }
  auto r = radvio({"replay", data, "--configs", "imu", "--no-figures", "--out", kTmp + "/bad_out"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("imu0/data.csv:103: expected 7 comma-separated fields"), std::string::npos)
      << r.output;
  // an image that only fails when decoded, half way through the replay: also with the
  // configurations on worker threads (the default) it is a clear error and exit 1, no hang
  const std::string undecodable = kTmp + "/undecodable";
  fs::remove_all(undecodable);
  test_support::writeRestingDataset(undecodable, 0.5);
  fs::resize_file(undecodable + "/cam0/data/250000000.png", 40);  // IHDR intact, data cut
  for (const char* jobs : {"0", "3"}) {
    r = radvio({"replay", undecodable, "--configs", "imu,rio,vio", "--jobs", jobs, "--no-figures",
                "--out", kTmp + "/undecodable_out"});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("cam0/data.csv:7: image "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("250000000.png cannot be decoded"), std::string::npos) << r.output;
  }
  r = radvio({"replay", kTmp + "/nothing_here", "--no-figures"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no such dataset folder"), std::string::npos) << r.output;
  r = radvio({"replay", data, "--configs", "rio,xyz"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown configuration 'xyz'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace rvio::sim
