// Faults end to end (SPEC §7, issue 8): each fault of the `faults:` section on a short flight
// through `radvio run`. The run never crashes, every output file is finite, the estimators'
// rejection counters and the injector's counts land in metrics.json, and the outcome is printed.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "rvio/eval/run_metrics.h"
#include "support/files.h"
#include "support/finite_outputs.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::eval::RunMetrics;
using rvio::test_support::radvio;
using rvio::test_support::readFile;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/fault_run";
const std::string kBase =
    readFile(std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/faults_short.yaml");
const std::vector<std::string> kConfigs = {"rio", "vio", "radvio", "rrxio"};

struct FaultRun {
  RunMetrics metrics;
  std::string output;
};

// Flies the base flight renamed `name` with `sections` appended (a `faults:` section unless
// `sections` starts a section itself); asserts it ran and is finite.
FaultRun runWithFaults(const std::string& name, const std::string& sections) {
  const std::string dir = kTmp + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = kBase;
  text.replace(text.find("name: faults_short"), 18, "name: " + name);
  const std::string file = dir + "/" + name + ".yaml";
  std::ofstream(file) << text << (sections[0] == ' ' ? "faults:\n" : "") << sections;
  const auto r = radvio({"run", file, "--out", dir, "--configs", "rio,vio,radvio,rrxio",
                         "--no-figures"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  int files = 0;
  const auto problems = rvio::test_support::nonFiniteOutputs(dir + "/" + name, &files);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_GE(files, 7);  // groundtruth + 4 estimates + metrics + results.csv at least
  FaultRun run{rvio::eval::readRunMetrics(dir + "/" + name + "/metrics.json"), r.output};
  EXPECT_EQ(run.metrics.configurations.size(), kConfigs.size());
  for (const std::string& c : kConfigs) {  // the outcome of every configuration is printed
    EXPECT_NE(r.output.find("  " + c + " "), std::string::npos) << r.output;
    const auto* m = run.metrics.find(c);
    EXPECT_TRUE(m && !m->rejected.empty()) << c << " has no rejection counts";
  }
  if (sections[0] == ' ') {
    EXPECT_NE(r.output.find("faults injected:"), std::string::npos) << r.output;
  }
  return run;
}

int64_t rejected(const RunMetrics& m, const std::string& config, const std::string& counter) {
  const auto* c = m.find(config);
  if (!c || !c->rejected.count(counter)) return -1;
  return c->rejected.at(counter);
}

int64_t injected(const RunMetrics& m, const std::string& what) {
  return m.faults.count(what) ? m.faults.at(what) : 0;
}

TEST(FaultRun, CameraBlackoutFramesAreRejectedAsBlack) {
  const FaultRun r = runWithFaults("blackout", "  camera_blackout: {start_s: 3, end_s: 6}\n");
  EXPECT_EQ(injected(r.metrics, "camera_blackout_images"), 60);  // 3 s at 20 Hz
  for (const std::string& c : kConfigs) EXPECT_EQ(rejected(r.metrics, c, "images_black"), 60) << c;
  EXPECT_NE(r.output.find("images_black=60"), std::string::npos) << r.output;
  // radar carries rio and radvio through the blackout
  for (const char* c : {"rio", "radvio"}) EXPECT_FALSE(r.metrics.find(c)->failed) << c;
}

TEST(FaultRun, RadarOutageLeavesTheCameraConfigurationsRunning) {
  const FaultRun r = runWithFaults("outage", "  radar_outage: {start_s: 3, end_s: 6}\n");
  EXPECT_EQ(injected(r.metrics, "radar_outage_scans"), 30);
  for (const char* c : {"vio", "radvio"}) EXPECT_FALSE(r.metrics.find(c)->failed) << c;
}

TEST(FaultRun, DroppedMessagesAreCountedBySeed) {
  const std::string faults = "  seed: 4\n  drop: {imu: 0.05, camera: 0.2, radar: 0.2}\n";
  const FaultRun r = runWithFaults("drops", faults);
  for (const char* k : {"dropped_imu", "dropped_camera", "dropped_radar"}) {
    EXPECT_GT(injected(r.metrics, k), 0) << k;
  }
  // a lost IMU sample is a gap, not a rejection; nothing else is rejected
  for (const std::string& c : kConfigs) EXPECT_EQ(rejected(r.metrics, c, "imu_duplicate"), 0);
  const FaultRun again = runWithFaults("drops_again", faults);
  EXPECT_EQ(again.metrics.faults, r.metrics.faults);  // the same seed drops the same messages
}

TEST(FaultRun, DuplicatedMessagesAreRejected) {
  const FaultRun r =
      runWithFaults("duplicates", "  duplicate: {imu: 0.05, camera: 0.2, radar: 0.2}\n");
  const int64_t imu = injected(r.metrics, "duplicated_imu");
  ASSERT_GT(imu, 0);
  ASSERT_GT(injected(r.metrics, "duplicated_camera"), 0);
  ASSERT_GT(injected(r.metrics, "duplicated_radar"), 0);
  for (const std::string& c : kConfigs) {
    EXPECT_EQ(rejected(r.metrics, c, "imu_duplicate"), imu) << c;  // every copy rejected
    EXPECT_GT(rejected(r.metrics, c, "images_late"), 0) << c;
    EXPECT_FALSE(r.metrics.find(c)->failed) << c << ": " << r.metrics.find(c)->failure_reason;
  }
  for (const char* c : {"rio", "radvio", "rrxio"}) {
    EXPECT_GT(rejected(r.metrics, c, "radar_late"), 0) << c;
  }
}

TEST(FaultRun, TimeOffsetsBetweenSensorsRunToTheEnd) {
  const FaultRun r = runWithFaults("time_offset", "  time_offset_s: {camera: 0.03, radar: -0.04}\n");
  EXPECT_EQ(injected(r.metrics, "shifted_camera"), 200);  // 10 s at 20 Hz
  EXPECT_EQ(injected(r.metrics, "shifted_radar"), 100);
  for (const std::string& c : kConfigs) {
    const auto* m = r.metrics.find(c);
    ASSERT_TRUE(m->ape_m) << c;  // scored: a finite estimate over the flight
  }
}

// the prior fault is the estimator section's perturbation (estimator_settings.h)
TEST(FaultRun, RadarExtrinsicPrior80DegreesOffConvergesInRadvio) {
  const FaultRun r =
      runWithFaults("prior80", "estimator: {radar_rotation_prior_error_deg: [0, 80, 0]}\n");
  EXPECT_NE(r.output.find("radar rotation error: 80.0° at start"), std::string::npos) << r.output;
  // the radvio extrinsic estimate starts 80° off the truth and ends near it
  const auto rows = [](const std::string& path) {
    std::vector<std::array<double, 8>> out;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header t,px,py,pz,qx,qy,qz,qw
    while (std::getline(in, line)) {
      std::array<double, 8> v{};
      std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3],
                  &v[4], &v[5], &v[6], &v[7]);
      out.push_back(v);
    }
    return out;
  };
  const std::string dir = kTmp + "/prior80/prior80/";
  const auto truth = rows(dir + "extrinsics_truth.csv");
  const auto estimate = rows(dir + "radvio_extrinsics.csv");
  ASSERT_EQ(truth.size(), 1u);
  ASSERT_GT(estimate.size(), 10u);
  const auto errorDeg = [&](const std::array<double, 8>& e) {
    double dot = 0;
    for (int i = 4; i < 8; ++i) dot += e[i] * truth[0][i];
    return 2.0 * std::acos(std::min(1.0, std::abs(dot))) * 180.0 / M_PI;
  };
  EXPECT_NEAR(errorDeg(estimate.front()), 80.0, 1.0);
  EXPECT_LT(errorDeg(estimate.back()), 10.0);
  EXPECT_FALSE(r.metrics.find("radvio")->failed) << r.metrics.find("radvio")->failure_reason;
}

}  // namespace

namespace {

// A recording keeps the scenario's faults (its folder is the undamaged stream): replay damages it
// as the live run did, to the same estimates and injector counts; --no-faults replays it whole.
TEST(FaultRun, ReplayOfARecordingAppliesTheRecordedFaults) {
  const std::string dir = kTmp + "/replayed";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = kBase;
  text.replace(text.find("name: faults_short"), 18, "name: replayed");
  const std::string file = dir + "/replayed.yaml";
  std::ofstream(file) << text << "faults:\n"
                      << "  camera_blackout: {start_s: 3, end_s: 4}\n"
                      << "  drop: {imu: 0.01, camera: 0.05, radar: 0.1}\n"
                      << "  duplicate: {imu: 0.01, radar: 0.1}\n"
                      << "  time_offset_s: {camera: 0.02, radar: -0.03}\n";
  auto r = radvio({"run", file, "--out", dir + "/live", "--configs", "rio,radvio", "--no-figures"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = radvio({"record", file, "--out", dir + "/data"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("radvio replay applies"), std::string::npos) << r.output;
  r = radvio({"replay", dir + "/data", "--out", dir + "/replay", "--configs", "rio,radvio",
              "--no-figures"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("faults injected:"), std::string::npos) << r.output;
  const std::string live = dir + "/live/replayed/", replay = dir + "/replay/replayed/";
  for (const char* name : {"rio.tum", "radvio.tum", "radvio_updates.csv"}) {
    EXPECT_EQ(readFile(live + name), readFile(replay + name)) << name;
  }
  const RunMetrics live_m = rvio::eval::readRunMetrics(live + "metrics.json");
  const RunMetrics replay_m = rvio::eval::readRunMetrics(replay + "metrics.json");
  EXPECT_EQ(live_m.faults, replay_m.faults);
  EXPECT_GT(injected(live_m, "dropped_radar"), 0);
  EXPECT_GT(injected(live_m, "camera_blackout_images"), 0);

  r = radvio({"replay", dir + "/data", "--out", dir + "/whole", "--configs", "radvio",
              "--no-figures", "--no-faults"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("faults injected:"), std::string::npos) << r.output;
  EXPECT_NE(readFile(live + "radvio.tum"), readFile(dir + "/whole/replayed/radvio.tum"));
  EXPECT_TRUE(rvio::eval::readRunMetrics(dir + "/whole/replayed/metrics.json").faults.empty());
}

}  // namespace
