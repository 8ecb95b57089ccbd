// --estimator-config on radvio run, replay and suite: the file reaches the estimators, the
// default (no file) is the harness's settings, a bad file is an error naming file:line and key
// before anything runs, and a recording without a stated Doppler noise says so once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/dataset_fixture.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace rvio::sim {
namespace {

using rvio::test_support::radvio;
using rvio::test_support::readFile;

namespace fs = std::filesystem;
const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/estimator_config_option";

std::string writeFile(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

// rio's estimate and radar updates on `data` with the extra arguments.
std::string rioResult(const std::string& data,
                      const std::string& out,
                      std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {
      "replay", data, "--configs", "rio", "--no-figures", "--jobs", "0", "--out", out};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = radvio(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return readFile(out + "/resting/rio.tum") + readFile(out + "/resting/rio_updates.csv");
}

TEST(EstimatorConfigOption, ReachesTheEstimatorAndTheDefaultIsTheHarnesss) {
  const std::string root = kTmp + "/replay";
  fs::remove_all(root);
  const std::string data = root + "/resting";
  test_support::writeRestingDataset(data, 2.0);
  const std::string plain = rioResult(data, root + "/plain");
  ASSERT_NE(plain.find(",1,1,"), std::string::npos) << plain;  // the 3 m point is fused
  // the harness's own values, written out: the same bits as no file
  const std::string same =
      writeFile(root + "/same.yaml",
                "radar: {doppler: {noise_variance: 0.02, max_unambiguous_speed_mps: 3.995}}\n");
  EXPECT_EQ(rioResult(data, root + "/same", {"--estimator-config", same}), plain);
  // rio's own map reaches rio: points nearer than 5 m are no longer fused
  const std::string near =
      writeFile(root + "/near.yaml", "rio: {radar: {doppler: {range_min_m: 5}}}\n");
  const std::string cut = rioResult(data, root + "/near", {"--estimator-config", near});
  EXPECT_NE(cut.find(",1,0,"), std::string::npos) << cut;
  EXPECT_EQ(cut.find(",1,1,"), std::string::npos) << cut;
  // another configuration's map does not touch rio
  const std::string other =
      writeFile(root + "/other.yaml", "radvio: {radar: {doppler: {range_min_m: 5}}}\n");
  EXPECT_EQ(rioResult(data, root + "/other", {"--estimator-config", other}), plain);
}

TEST(EstimatorConfigOption, RecordingWithoutStatedNoiseSaysSoOnce) {
  const std::string root = kTmp + "/unstated";
  fs::remove_all(root);
  const std::string data = root + "/resting";
  test_support::writeRestingDataset(data, 0.5);
  const char* note = "states no doppler_noise_std_mps";
  auto r =
      radvio({"replay", data, "--configs", "rio,radvio", "--no-figures", "--out", root + "/a"});
  EXPECT_EQ(r.output.find(note), std::string::npos) << r.output;
  test_support::removeLinesContaining(data + "/radar0/radar.yaml", "doppler_noise_std_mps");
  r = radvio({"replay", data, "--configs", "rio,radvio", "--no-figures", "--out", root + "/b"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const size_t first = r.output.find(note);
  ASSERT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(note, first + 1), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.002"), std::string::npos) << r.output;
}

TEST(EstimatorConfigOption, BadFileIsAnErrorNamingFileLineAndKey) {
  const std::string bad = writeFile(kTmp + "/bad/bad.yaml",
                                    "max_features: 30\nradvio:\n  vision: {fast_threshold: x}\n");
  const std::string scenario = std::string(RVIO_SOURCE_DIR) + "/scenarios/default.yaml";
  const std::vector<std::vector<std::string>> commands = {
      {"replay", kTmp + "/no_dataset", "--estimator-config", bad},
      {"run", scenario, "--out", kTmp + "/bad/run", "--estimator-config", bad},
      {"suite", scenario, "--out", kTmp + "/bad/suite", "--estimator-config", bad}};
  for (const auto& args : commands) {
    const auto r = radvio(args);
    EXPECT_EQ(r.exit_code, 1) << args[0] << ": " << r.output;
    EXPECT_NE(r.output.find("bad.yaml:3:"), std::string::npos) << args[0] << ": " << r.output;
    EXPECT_NE(r.output.find("radvio.vision.fast_threshold"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(kTmp + "/bad/run/default"));  // nothing flown
  EXPECT_FALSE(fs::exists(kTmp + "/bad/suite/default"));
  const auto r =
      radvio({"replay", kTmp + "/no_dataset", "--estimator-config", kTmp + "/none.yaml"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("none.yaml"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace rvio::sim
