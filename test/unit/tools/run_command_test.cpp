// `radvio run` / `record` refuse bad input with a clear message and a non-zero exit (no flight).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rvio/process/process.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace {

using rvio::test_support::radvio;
using rvio::test_support::readFile;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/run_command";
const std::string kShort = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/pipeline_short.yaml";


TEST(RunCommand, BadInputIsAClearError) {
  std::filesystem::create_directories(kTmp);
  const std::string bad = std::string(RVIO_SOURCE_DIR) + "/test/data/bad_scenarios/unknown_key.yaml";
  auto r = radvio({"run", bad, "--out", kTmp});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("unknown_key.yaml:"), std::string::npos) << r.output;
  r = radvio({"run", kShort, "--configs", "radvio,nope", "--out", kTmp});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown configuration 'nope'"), std::string::npos) << r.output;
  r = radvio({"record", kShort});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--out DATASET is required"), std::string::npos) << r.output;
  r = radvio({"record", kShort, "--out", kTmp + "/ds", "--png-compression", "13"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--png-compression: expects an integer in [0, 12], got '13'"),
            std::string::npos) << r.output;

  r = radvio({"run", kShort, "--out", kTmp, "--progress", kTmp + "/no/such/folder/p"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--progress " + kTmp + "/no/such/folder/p: cannot be written"),
            std::string::npos) << r.output;

  std::stringstream text;
  text << std::ifstream(kShort).rdbuf();
  std::string yaml = text.str();
  const std::string camera = "camera: {width: 240, height: 180}";
  yaml.replace(yaml.find(camera), camera.size(),
               "camera: {width: 240, height: 180, blur_subframes: 2}");
  std::ofstream(kTmp + "/blur.yaml") << yaml;
  r = radvio({"run", kTmp + "/blur.yaml", "--out", kTmp, "--no-figures"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("blur_subframes > 1"), std::string::npos) << r.output;
}

}  // namespace
