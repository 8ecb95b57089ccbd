// `radvio eval` end to end on small TUM fixtures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rvio/eval/run_metrics.h"
#include "support/radvio_process.h"

using namespace rvio;
using namespace rvio::eval;
using rvio::process::ProcessResult;
using rvio::test_support::radvio;

namespace {

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/eval_command";

std::string writeFile(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(kTmp);
  const std::string path = kTmp + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Straight line at 1 m per pose, 10 Hz; the estimate with a lateral slide of `slide` m per metre.
std::string lineTum(const std::string& name, double slide, const std::string& extra = "") {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  char row[128];
  for (int k = 0; k <= 40; ++k) {
    std::snprintf(row, sizeof row, "%.9f %d %.9f 0 0 0 0 1\n", 0.1 * k, k, slide * k);
    text += row;
  }
  return writeFile(name, text + extra);
}

}  // namespace

TEST(EvalCommand, PrintsAndWritesMetrics) {
  const std::string gt = lineTum("gt.tum", 0.0), est = lineTum("est.tum", 0.01);
  const std::string json = kTmp + "/out.json";
  const ProcessResult r = radvio({"eval", gt, est, "--json", json, "--name", "radvio"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("status        ok"), std::string::npos) << r.output;
  // final drift: 0.4 m after 40 m = 1 cm/m
  EXPECT_NE(r.output.find("1.0000 cm/m"), std::string::npos) << r.output;
  const RunMetrics m = readRunMetrics(json);
  ASSERT_TRUE(m.find("radvio"));
  EXPECT_NEAR(*m.find("radvio")->drift_cm_per_m, 1.0, 1e-9);
  EXPECT_NEAR(*m.length_m, 40.0, 1e-9);
  EXPECT_NEAR(*m.duration_s, 4.0, 1e-9);
}

TEST(EvalCommand, BlownUpEstimateIsAFailedResultNotAnError) {
  const std::string gt = lineTum("gt2.tum", 0.0);
  const std::string est = writeFile("nan.tum", "0 0 0 0 0 0 0 1\n0.1 nan 0 0 0 0 0 1\n");
  const ProcessResult r = radvio({"eval", gt, est});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("status        failed: non-finite pose"), std::string::npos) << r.output;
}

TEST(EvalCommand, BadFilesAndArgumentsGiveClearErrors) {
  const std::string gt = lineTum("gt3.tum", 0.0);
  const std::string bad = writeFile("short_row.tum", "0 0 0 0 0 0 0 1\n0.1 1 2 3\n");
  ProcessResult r = radvio({"eval", gt, bad});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("short_row.tum:2: expected 8 numbers"), std::string::npos) << r.output;

  r = radvio({"eval", gt, kTmp + "/missing.tum"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("missing.tum: does not exist"), std::string::npos) << r.output;

  r = radvio({"eval", writeFile("empty.tum", "# nothing\n"), gt});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("empty.tum: no pose in the file"), std::string::npos) << r.output;

  r = radvio({"eval", gt});
  EXPECT_EQ(r.exit_code, 2);
  r = radvio({"eval", gt, gt, "--max-gt-gap", "-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--max-gt-gap"), std::string::npos) << r.output;
}

TEST(EvalCommand, EstimateStampWithoutGroundTruthIsAnError) {
  // ground truth 0..4 s at 10 Hz; an estimate pose at 4.5 s has no ground truth to compare with
  const std::string gt = lineTum("gt4.tum", 0.0);
  const std::string est = lineTum("late.tum", 0.0, "4.5 45 0 0 0 0 0 1\n");
  ProcessResult r = radvio({"eval", gt, est});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("late.tum against "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("estimate stamp t=4.500000 s is outside the ground truth [0.000000 s, "
                          "4.000000 s]"),
            std::string::npos)
      << r.output;
  // estimate poses between the 100 ms samples: interpolated, unless the gap allowed is shorter
  const std::string mid = writeFile("mid.tum", "0.05 0.5 0 0 0 0 0 1\n3.95 39.5 0 0 0 0 0 1\n");
  r = radvio({"eval", gt, mid, "--max-gt-gap", "0.1"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("longest interval 100.000 ms"), std::string::npos) << r.output;
  r = radvio({"eval", gt, mid});  // default 20 ms
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("falls in a ground-truth gap from 0.000000 s to 0.100000 s"),
            std::string::npos)
      << r.output;
}
