// `radvio sim` is deterministic: the same seed writes byte-identical imu.csv and groundtruth.tum;
// another seed changes the IMU noise but not the flight. The run folder holds every file.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/files.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::test_support::readFile;

fs::path runSim(const std::string& tag, const std::vector<std::string>& extra) {
  const fs::path out = fs::path(RVIO_TEST_TMP_DIR) / ("determinism_" + tag);
  fs::remove_all(out);
  std::vector<std::string> args = {"sim", RVIO_SOURCE_DIR "/test/data/scenarios/short.yaml",
                                   "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto run = rvio::test_support::radvio(args);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return out / "short";
}

TEST(SimDeterminism, SameSeedSameBytesOtherSeedOtherNoiseSameFlight) {
  const fs::path a = runSim("a", {}), b = runSim("b", {}), c = runSim("c", {"--seed", "12345"});
  for (const char* f : {"groundtruth.tum", "groundtruth.csv", "imu.csv", "imu_bias.csv",
                        "config.yaml", "manifest.json"}) {
    EXPECT_TRUE(fs::exists(a / f)) << f;
  }
  const std::string imu_a = readFile(a / "imu.csv");
  EXPECT_GT(imu_a.size(), 1000u);
  EXPECT_EQ(imu_a, readFile(b / "imu.csv"));
  EXPECT_EQ(readFile(a / "groundtruth.tum"), readFile(b / "groundtruth.tum"));
  EXPECT_NE(imu_a, readFile(c / "imu.csv"));
  EXPECT_EQ(readFile(a / "groundtruth.tum"), readFile(c / "groundtruth.tum"));
  EXPECT_EQ(readFile(a / "groundtruth.csv"), readFile(c / "groundtruth.csv"));
  // the effective config records the seed used
  EXPECT_NE(readFile(c / "config.yaml").find("seed: 12345"), std::string::npos);
  EXPECT_NE(readFile(c / "manifest.json").find("\"seed\": 12345"), std::string::npos);
  // 6 s at 200 Hz: samples 0..1200 plus a header line
  const std::string tum = readFile(a / "groundtruth.tum");
  EXPECT_EQ(std::count(imu_a.begin(), imu_a.end(), '\n'), 1202);
  EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 1202);
}

}  // namespace
