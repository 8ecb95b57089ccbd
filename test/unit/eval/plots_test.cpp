// Tests for eval/src/plots.cpp: tools/plot_run.py on a fixture run folder: the three figures exist,
// and missing inputs are skipped.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "rvio/eval/plots.h"
#include "rvio/eval/run_folder.h"

using namespace rvio;
using namespace rvio::eval;
namespace fs = std::filesystem;

namespace {

const std::string kScript = std::string(RVIO_SOURCE_DIR) + "/tools/plot_run.py";

// A figure-eight at up to ~13 m/s written with writeRunFolder (the writer `radvio run` uses):
// estimates drift (rio blows up), radar inliers drop when fast, the radar extrinsic converges
// from an 80° error about the radar y axis.
RunMetrics writeFixtureRun(const fs::path& dir) {
  RunOutput run;
  run.scenario = "fixture";
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.1 * k, w = 2 * M_PI / 60.0;
    StampedPose p;
    p.t_ns = secondsToNs(t);
    p.p_IB_I = Eigen::Vector3d(100 * std::sin(w * t), 40 * std::sin(2 * w * t), 2.0);
    p.q_IB = Eigen::AngleAxisd(w * t, Eigen::Vector3d::UnitZ());
    run.ground_truth.push_back(p);
  }
  const Trajectory& gt = run.ground_truth;
  const struct {
    const char* name;
    double drift;
  } configs[] = {{"rio", 0.0}, {"vio", 0.004}, {"radvio", 0.001}, {"rrxio", 0.002}};
  for (const auto& c : configs) {
    ConfigurationOutput out;
    out.name = c.name;
    out.estimate = gt;
    for (size_t k = 0; k < gt.size(); ++k) {
      const double s = static_cast<double>(k);
      out.estimate[k].p_IB_I += out.name == "rio"
                                    ? Eigen::Vector3d(1e-3 * s * s, -5e-4 * s * s, 0)  // diverges
                                    : Eigen::Vector3d(c.drift * s, -c.drift * s * 0.5, 0);
    }
    for (size_t k = 1; k < gt.size() && out.name != "vio"; ++k) {
      RadarUpdateRecord u;
      u.t_ns = gt[k].t_ns;
      u.speed_mps = (gt[k].p_IB_I - gt[k - 1].p_IB_I).norm() / 0.1;
      u.radar_points = 40 - static_cast<int>(2.5 * u.speed_mps);
      u.doppler_inliers =
          static_cast<int>((u.speed_mps > 4.0 ? 0.25 : 0.9) * u.radar_points * (1 - c.drift * 50));
      out.radar_updates.push_back(u);
    }
    if (out.name == "radvio") {
      for (int k = 0; k <= 600; ++k) {
        const double t = 0.1 * k, err = 80.0 * std::exp(-t / 3.0) * M_PI / 180.0;
        ExtrinsicRecord e;
        e.t_ns = secondsToNs(t);
        e.p_BR_B = Eigen::Vector3d(0.1 + 0.05 * std::exp(-t / 5.0), 0, -0.05);
        e.q_BR = Eigen::AngleAxisd(err, Eigen::Vector3d::UnitY());
        out.radar_extrinsic.push_back(e);
      }
    }
    run.configurations.push_back(out);
  }
  run.radar_extrinsic_truth = ExtrinsicRecord{0, Eigen::Vector3d(0.1, 0, -0.05), {1, 0, 0, 0}};
  return writeRunFolder(dir.string(), run);
}

}  // namespace

TEST(PlotRun, WritesTheThreeFigures) {
  if (!pythonHasModule(systemPython(), "matplotlib")) GTEST_SKIP() << "python3-matplotlib missing";
  const fs::path dir = fs::path(RVIO_TEST_TMP_DIR) / "plot_run" / "fixture";
  fs::remove_all(dir);
  const RunMetrics m = writeFixtureRun(dir);
  EXPECT_TRUE(m.find("rio")->failed);  // so the figure labels it "(failed)"
  EXPECT_FALSE(m.find("radvio")->failed) << m.find("radvio")->failure_reason;
  const rvio::process::ProcessResult r = runPlotScript(kScript, dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* png : {"xy.png", "radar_updates.png", "radar_extrinsic.png"}) {
    const fs::path p = dir / "figures" / png;
    ASSERT_TRUE(fs::exists(p)) << p << "\n" << r.output;
    EXPECT_GT(fs::file_size(p), 10000u) << p;  // a real figure, not an empty canvas
    std::ifstream f(p, std::ios::binary);
    char magic[4] = {};
    f.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  }
}

TEST(PlotRun, MissingInputsAreSkippedNotFatal) {
  if (!pythonHasModule(systemPython(), "matplotlib")) GTEST_SKIP() << "python3-matplotlib missing";
  const fs::path dir = fs::path(RVIO_TEST_TMP_DIR) / "plot_run" / "sparse";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "groundtruth.tum") << "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n2 2 1 0 0 0 0 1\n";
  std::ofstream(dir / "vio.tum") << "0 0 0 0 0 0 0 1\n1 nan 0 0 0 0 0 1\ngarbage\n";
  std::ofstream(dir / "vio_updates.csv") << "t,radar_points\n0,3\n";  // doppler_inliers missing
  std::ofstream(dir / "metrics.json") << "{ not json";
  const rvio::process::ProcessResult r = runPlotScript(kScript, dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "figures" / "xy.png")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "figures" / "radar_updates.png"));
  EXPECT_NE(r.output.find("missing column(s) doppler_inliers"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("radar_extrinsic.png skipped"), std::string::npos) << r.output;

  const rvio::process::ProcessResult bad = runPlotScript(kScript, (dir / "no_such_dir").string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("is not a folder"), std::string::npos) << bad.output;
}
