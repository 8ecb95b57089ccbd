// `radvio sim` writes radar.csv and radar.yaml; same seed, same bytes; the radar can be disabled.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rvio/sensors/radar/radar_io.h"
#include "rvio/sensors/radar/radar_settings.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::RadarScan;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path runSim(const std::string& tag, const std::string& scenario,
                const std::vector<std::string>& extra) {
  const fs::path out = fs::path(RVIO_TEST_TMP_DIR) / ("radar_run_" + tag);
  fs::remove_all(out);
  std::vector<std::string> args = {"sim", scenario, "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto run = rvio::test_support::radvio(args);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return out / "radar_short";
}

const std::string kScenario = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/radar_short.yaml";

TEST(RadarRun, WritesRadarCsvAndYamlDeterministically) {
  const fs::path a = runSim("a", kScenario, {}), b = runSim("b", kScenario, {});
  const fs::path c = runSim("c", kScenario, {"--seed", "99"});
  ASSERT_TRUE(fs::exists(a / "radar.csv"));
  ASSERT_TRUE(fs::exists(a / "radar.yaml"));
  const std::string csv = readFile(a / "radar.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), rvio::sensors::kRadarCsvHeader);
  EXPECT_EQ(csv, readFile(b / "radar.csv"));
  EXPECT_NE(csv, readFile(c / "radar.csv"));  // the noise follows the seed

  // radar.yaml reads back into the scenario's settings
  rvio::config::Diagnostics diag((a / "radar.yaml").string());
  const YAML::Node root = rvio::config::loadYamlFile((a / "radar.yaml").string(), diag);
  rvio::config::MapReader top(root, "", diag);
  std::string name;
  top.required("name", name);
  rvio::config::MapReader ext = top.map("extrinsics", true);
  Eigen::Vector4d q;
  Eigen::Vector3d p;
  ext.required("q_BR_xyzw", q);
  ext.required("p_BR_B", p);
  ext.finish();
  rvio::config::MapReader radar = top.map("radar", true);
  rvio::sensors::RadarParams params;
  params.read(radar);
  radar.finish();
  top.finish();
  ASSERT_NO_THROW(diag.throwIfAny());
  EXPECT_EQ(params.max_points, 64);
  EXPECT_NEAR(q.y(), std::sin(2.5 * M_PI / 180), 1e-12);  // 5° pitch
  EXPECT_NEAR((p - Eigen::Vector3d(0.1, 0.0, -0.03)).norm(), 0.0, 1e-12);

  // 4 s at 10 Hz; every point inside range and FoV; the boxes ahead are seen
  const std::vector<RadarScan> scans =
      rvio::sensors::readRadarCsv((a / "radar.csv").string(), 18'400'000);
  EXPECT_GE(scans.size(), 30u);
  EXPECT_LE(scans.size(), 40u);
  size_t points = 0;
  for (const RadarScan& s : scans) {
    EXPECT_LE(s.points.size(), 64u);
    for (const auto& pt : s.points) {
      ++points;
      EXPECT_LE(pt.p_R.norm(), params.max_range_m);
      EXPECT_GT(pt.p_R.x(), 0.0);
      EXPECT_LE(std::abs(pt.v_r), params.v_max_mps + 1e-6);
    }
  }
  EXPECT_GT(points, 30u);
  EXPECT_NE(readFile(a / "manifest.json").find("\"radar_scans\": "), std::string::npos);
  EXPECT_NE(readFile(a / "config.yaml").find("rpy_BR_deg"), std::string::npos);
}

TEST(RadarRun, DisabledRadarWritesNoRadarFiles) {
  const fs::path tmp = fs::path(RVIO_TEST_TMP_DIR) / "radar_disabled.yaml";
  std::string text = readFile(kScenario);
  text.replace(text.find("  radar:\n"), 9, "  radar:\n    enabled: false\n");
  {
    std::ofstream out(tmp);
    out << text;
  }
  fs::copy_file(fs::path(RVIO_SOURCE_DIR) / "test/data/scenarios/two_boxes.xml",
                fs::path(RVIO_TEST_TMP_DIR) / "two_boxes.xml", fs::copy_options::overwrite_existing);
  const fs::path d = runSim("disabled", tmp.string(), {});
  EXPECT_TRUE(fs::exists(d / "imu.csv"));
  EXPECT_FALSE(fs::exists(d / "radar.csv"));
  EXPECT_FALSE(fs::exists(d / "radar.yaml"));
}

// Fog and darkness are camera settings: the radar of a recorded flight does not change by a byte.
TEST(RadarRun, FogAndDarknessLeaveRadarScansByteIdentical) {
  const fs::path dir = fs::path(RVIO_TEST_TMP_DIR) / "radar_fog";
  fs::create_directories(dir);
  fs::copy_file(fs::path(RVIO_SOURCE_DIR) / "test/data/scenarios/two_boxes.xml",
                dir / "two_boxes.xml", fs::copy_options::overwrite_existing);
  std::string base = readFile(kScenario);
  base.replace(base.find("duration_s: 4"), 13, "duration_s: 1.5");
  const char* cameras[] = {
      "  camera: {width: 160, height: 120}\n",
      "  camera: {width: 160, height: 120, fog: {visibility_m: 1.5}}\n",
      "  camera: {width: 160, height: 120, lighting: {ambient: 0, headlight: 0, "
      "scene_lights: false, sky: 0}}\n"};
  std::vector<std::string> radar, image;
  for (int k = 0; k < 3; ++k) {
    std::string text = base;
    text.replace(text.find("sensors:\n") + 9, 0, cameras[k]);
    const fs::path scenario = dir / ("variant" + std::to_string(k) + ".yaml");
    {
      std::ofstream out(scenario);
      out << text;
    }
    const fs::path out = dir / ("dataset" + std::to_string(k));
    fs::remove_all(out);
    const auto run =
        rvio::test_support::radvio({"record", scenario.string(), "--out", out.string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    radar.push_back(readFile(out / "radar0/data.csv"));
    std::vector<fs::path> pngs;
    for (const auto& e : fs::directory_iterator(out / "cam0/data")) pngs.push_back(e.path());
    ASSERT_FALSE(pngs.empty());
    std::sort(pngs.begin(), pngs.end());
    image.push_back(readFile(pngs.back()));
  }
  // the variants do change what the camera sees
  EXPECT_NE(image[0], image[1]);
  EXPECT_NE(image[0], image[2]);
  EXPECT_GT(std::count(radar[0].begin(), radar[0].end(), '\n'), 30);
  EXPECT_EQ(radar[0], radar[1]) << "fog changed the radar";
  EXPECT_EQ(radar[0], radar[2]) << "darkness changed the radar";
}

}  // namespace
