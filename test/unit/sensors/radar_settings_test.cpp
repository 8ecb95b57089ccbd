// Tests for sensors/src/radar/radar_settings.cpp: the scenario's radar section, its round trip,
// the extrinsics and clear errors.
#include "rvio/sensors/radar/radar_settings.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rvio::sensors {
namespace {

using config::ConfigError;
using config::Diagnostics;
using config::MapReader;

TEST(RadarSettings, ReadWriteRoundTripAndExtrinsics) {
  Diagnostics diag("scenario.yaml");
  const YAML::Node root = config::parseYamlString(
      "radar:\n  enabled: false\n  p_BR_B: [0.2, 0.0, -0.05]\n  rpy_BR_deg: [0, 80, 0]\n"
      "  v_max_mps: 6\n",
      diag);
  MapReader top(root, "", diag);
  MapReader section = top.map("radar");
  RadarSettings s;
  s.read(section);
  top.finish();
  ASSERT_NO_THROW(diag.throwIfAny());
  EXPECT_FALSE(s.enabled);
  EXPECT_EQ(s.params.v_max_mps, 6.0);
  // 80° about y: the boresight x_R points down-forward, R_BR x = (cos 80°, 0, −sin 80°)
  const Eigen::Vector3d x_R = s.extrinsics().q_BS * Eigen::Vector3d::UnitX();
  EXPECT_LT(
      (x_R - Eigen::Vector3d(std::cos(80 * M_PI / 180), 0, -std::sin(80 * M_PI / 180))).norm(),
      1e-12);
  EXPECT_EQ(s.extrinsics().p_BS_B, Eigen::Vector3d(0.2, 0.0, -0.05));

  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "radar" << YAML::Value << YAML::BeginMap;
  s.write(out);
  out << YAML::EndMap << YAML::EndMap;
  Diagnostics diag2("written.yaml");
  const YAML::Node again = config::parseYamlString(out.c_str(), diag2);
  MapReader top2(again, "", diag2);
  MapReader section2 = top2.map("radar");
  RadarSettings t;
  t.read(section2);
  top2.finish();
  ASSERT_NO_THROW(diag2.throwIfAny()) << out.c_str();
  EXPECT_EQ(t.params.toYaml(), s.params.toYaml());
  EXPECT_EQ(t.rpy_BR_deg, s.rpy_BR_deg);
  EXPECT_EQ(t.enabled, s.enabled);
}

TEST(RadarSettings, BadSectionGetsClearErrors) {
  Diagnostics diag("scenario.yaml");
  const YAML::Node root = config::parseYamlString(
      "radar:\n  p_BR_B: [0, 0]\n  rpy_BR_deg: [0, 500, 0]\n  fov_az_deg: 190\n  typo: 1\n", diag);
  MapReader top(root, "", diag);
  MapReader section = top.map("radar");
  RadarSettings s;
  s.read(section);
  top.finish();
  try {
    diag.throwIfAny();
    FAIL() << "expected errors";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("radar.p_BR_B"), std::string::npos) << what;
    EXPECT_NE(what.find("radar.rpy_BR_deg"), std::string::npos) << what;
    EXPECT_NE(what.find("radar.fov_az_deg"), std::string::npos) << what;
    EXPECT_NE(what.find("radar.typo"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rvio::sensors
