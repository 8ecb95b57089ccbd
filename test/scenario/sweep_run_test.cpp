// `radvio sweep` end to end: a 2-point sweep of short flights writes a well-formed table (md, csv)
// and plot, every number finite; a bad parameter is refused before anything flies.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "support/files.h"
#include "support/finite_outputs.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::test_support::radvio;
using rvio::test_support::readFile;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/sweep_run";
const std::string kBase = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/pipeline_short.yaml";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SweepRun, TwoPointSweepWritesTableAndPlot) {
  fs::remove_all(kTmp);
  const auto r = radvio({"sweep", kBase, "--param", "trajectory.speed_mps", "--values", "2,3.5",
                         "--duration", "4", "--out", kTmp, "--jobs", "2", "--configs",
                         "rio,vio,radvio"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // the variants, their runs and the table
  for (const char* v : {"pipeline_short_speed_mps_2", "pipeline_short_speed_mps_3.5"}) {
    EXPECT_TRUE(fs::exists(kTmp + "/scenarios/" + v + ".yaml")) << v;
    EXPECT_TRUE(fs::exists(kTmp + "/runs/" + v + "/metrics.json")) << v << "\n" << r.output;
  }
  const auto csv = lines(readFile(kTmp + "/sweep.csv"));
  ASSERT_EQ(csv.size(), 1u + 2 * 3) << readFile(kTmp + "/sweep.csv");
  EXPECT_EQ(csv[0], "value,configuration,status,ape_m,rpe10_m,drift_cm_per_m,"
                    "radar_points_per_scan,radar_inliers_per_scan,reason");
  const std::vector<std::string> order = {"2,rio,", "2,vio,", "2,radvio,", "3.5,rio,", "3.5,vio,",
                                          "3.5,radvio,"};
  for (size_t i = 0; i < order.size(); ++i) {
    EXPECT_EQ(csv[i + 1].rfind(order[i], 0), 0u) << csv[i + 1];
    const std::string status = csv[i + 1].substr(order[i].size(), 2);
    EXPECT_TRUE(status == "ok" || status == "fa") << csv[i + 1];
  }
  // rio and radvio see the radar: a positive mean of points per scan; vio none
  const auto field = [](const std::string& line, int k) {
    std::istringstream in(line);
    std::string f;
    for (int i = 0; i <= k; ++i) std::getline(in, f, ',');
    return f;
  };
  EXPECT_GT(std::stod(field(csv[1], 6)), 0.0) << csv[1];
  EXPECT_EQ(field(csv[2], 6), "") << csv[2];
  EXPECT_GT(std::stod(field(csv[3], 7)), 0.0) << csv[3];
  const std::string md = readFile(kTmp + "/sweep.md");
  EXPECT_NE(md.find("| trajectory.speed_mps | rio | vio | radvio |"), std::string::npos) << md;
  EXPECT_NE(md.find("\n| 3.5 | "), std::string::npos) << md;
  EXPECT_NE(r.output.find("**APE [m]**"), std::string::npos) << r.output;  // printed as well
  // the plot: a PNG of a real figure
  const std::string png = readFile(kTmp + "/sweep.png");
  ASSERT_GT(png.size(), 10000u) << r.output;
  EXPECT_EQ(png.substr(1, 3), "PNG");
  int files = 0;
  const auto problems = rvio::test_support::nonFiniteOutputs(kTmp, &files);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_GE(files, 9);
}

TEST(SweepRun, BadParameterIsRefusedBeforeFlying) {
  const std::string out = kTmp + "_bad";
  fs::remove_all(out);
  const auto r = radvio({"sweep", kBase, "--param", "trajectory.speed", "--values", "2,3",
                         "--out", out});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'trajectory.speed' is not a known key; allowed here:"),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/runs"));
  const auto v = radvio({"sweep", kBase, "--param", "trajectory.speed_mps", "--values", "2,-1"});
  EXPECT_EQ(v.exit_code, 2) << v.output;
  EXPECT_NE(v.output.find("trajectory.speed_mps=-1: 'trajectory.speed_mps' must be a number in"),
            std::string::npos) << v.output;
  EXPECT_EQ(radvio({"sweep", kBase, "--values", "2"}).exit_code, 2);  // no --param
  EXPECT_EQ(radvio({"sweep", "--preset", "nope"}).exit_code, 2);
}

}  // namespace
