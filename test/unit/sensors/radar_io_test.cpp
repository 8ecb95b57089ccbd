// radar.csv and radar.yaml: round trips and clear errors.
#include "rvio/sensors/radar/radar_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace rvio::sensors {
namespace {

TEST(RadarIo, CsvRoundTrip) {
  std::vector<RadarScan> scans(3);
  scans[0].t_ns = 800'000;
  scans[1].t_ns = 100'800'000;  // empty: no rows
  scans[2].t_ns = 12'345'678'901;
  for (int k = 0; k < 4; ++k) {
    RadarPoint p;
    p.p_R = {1.0 + k, -0.5 * k, 0.25};
    p.v_r = -0.133 * k;
    p.snr_db = 20.5 + k;
    scans[k % 2 == 0 ? 0 : 2].points.push_back(p);
  }
  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/radar_roundtrip.csv";
  {
    std::ofstream out(path);
    writeRadarCsvHeader(out);
    for (const auto& s : scans) appendRadarCsv(out, s);
  }
  const std::vector<RadarScan> back = readRadarCsv(path, 18'400'000);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].t_ns, 800'000);
  EXPECT_EQ(back[1].t_ns, 12'345'678'901);
  EXPECT_EQ(back[1].chirp_duration_ns, 18'400'000);
  ASSERT_EQ(back[0].points.size(), 2u);
  EXPECT_LT((back[0].points[1].p_R - scans[0].points[1].p_R).norm(), 1e-6);
  EXPECT_NEAR(back[1].points[1].v_r, scans[2].points[1].v_r, 1e-6);
  EXPECT_NEAR(back[1].points[0].snr_db, scans[2].points[0].snr_db, 1e-3);
  std::ifstream in(path);
  std::string first_row;
  std::getline(in, first_row);
  std::getline(in, first_row);
  EXPECT_EQ(first_row.substr(0, 12), "0.000800000,");
}

TEST(RadarIo, BadCsvNamesFileAndLine) {
  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/radar_bad.csv";
  {
    std::ofstream out(path);
    out << kRadarCsvHeader << "\n0.1,1,2,3,0.5,20\n0.1,1,2,oops,0.5,20\n";
  }
  try {
    readRadarCsv(path, 0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("radar_bad.csv:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readRadarCsv(path + ".missing", 0), std::runtime_error);
}

TEST(RadarIo, YamlIsReadableBack) {
  RadarParams params;
  params.v_max_mps = 5.5;
  SensorExtrinsics T_BR;
  T_BR.q_BS = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  T_BR.p_BS_B = {0.1, 0.0, -0.03};
  const std::string text = radarYaml("radar0", params, T_BR);
  config::Diagnostics diag("radar.yaml");
  const YAML::Node root = config::parseYamlString(text, diag);
  config::MapReader top(root, "", diag);
  std::string name;
  top.required("name", name);
  config::MapReader ext = top.map("extrinsics", true);
  Eigen::Vector4d q;
  Eigen::Vector3d p;
  ext.required("q_BR_xyzw", q);
  ext.required("p_BR_B", p);
  ext.finish();
  config::MapReader radar = top.map("radar", true);
  RadarParams back;
  back.read(radar);
  radar.finish();
  top.finish();
  ASSERT_NO_THROW(diag.throwIfAny());
  EXPECT_EQ(name, "radar0");
  EXPECT_EQ(back.v_max_mps, 5.5);
  EXPECT_NEAR(q.y(), T_BR.q_BS.y(), 1e-14);
  EXPECT_NEAR(q.w(), T_BR.q_BS.w(), 1e-14);
  EXPECT_EQ(p, T_BR.p_BS_B);
}

}  // namespace
}  // namespace rvio::sensors
