// The default run (docs/simulation.md): `radvio sim scenarios/default.yaml` flies the whole minute, tracks
// the figure-eight closely and writes a complete, consistent run folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "rvio/eval/trajectory.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::test_support::readFile;

double jsonNumber(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\": ([-0-9.eE+]+)");
  if (!std::regex_search(json, m, re)) return std::nan("");
  return std::stod(m[1]);
}

TEST(DefaultScenario, FliesAMinuteAndWritesTheRunFolder) {
  const fs::path out = fs::path(RVIO_TEST_TMP_DIR) / "default_scenario";
  fs::remove_all(out);
  const auto run = rvio::test_support::radvio(
      {"sim", RVIO_SOURCE_DIR "/scenarios/default.yaml", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path dir = out / "default";
  const std::string manifest = readFile((dir / "manifest.json").string());
  EXPECT_EQ(jsonNumber(manifest, "sim_duration_s"), 60.0);
  EXPECT_EQ(jsonNumber(manifest, "imu_samples"), 12001.0);
  EXPECT_LT(jsonNumber(manifest, "tracking_rms_m"), 0.05);
  EXPECT_EQ(jsonNumber(manifest, "saturated_steps"), 0.0);
  EXPECT_GT(jsonNumber(manifest, "real_time_factor"), 0.0);
  EXPECT_NE(manifest.find("\"mujoco_version\": \"2.2.2\""), std::string::npos);
  // the ground truth reads back as a TUM trajectory of a real flight (path of over 150 m)
  const rvio::eval::Trajectory gt = rvio::eval::readTum((dir / "groundtruth.tum").string());
  ASSERT_EQ(gt.size(), 12001u);
  double length = 0;
  for (size_t k = 1; k < gt.size(); ++k) length += (gt[k].p_IB_I - gt[k - 1].p_IB_I).norm();
  EXPECT_GT(length, 150.0);
  EXPECT_LT((gt.back().p_IB_I - gt.front().p_IB_I).norm(), 0.05);  // back over the start
}

}  // namespace
