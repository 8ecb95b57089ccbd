// Tests for sensors/src/camera/camera_settings.cpp: the camera's settings section, its defaults,
// round trip, extrinsics and errors.
#include "rvio/sensors/camera/camera_settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rvio/config/yaml_config.h"

namespace rvio::sensors {
namespace {

CameraSettings readYaml(const std::string& text) {
  config::Diagnostics diag("camera.yaml");
  const YAML::Node root = config::parseYamlString(text, diag);
  config::MapReader r(root, "camera", diag);
  const CameraSettings s = CameraSettings::read(r);
  diag.throwIfAny();
  return s;
}

std::string writeYaml(const CameraSettings& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  s.write(out);
  out << YAML::EndMap;
  return out.c_str();
}

std::string errorOf(const std::string& text) {
  try {
    readYaml(text);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CameraSettingsRead, DefaultsAndValues) {
  const CameraSettings d = readYaml("{}");
  EXPECT_EQ(d.width, 720);
  EXPECT_EQ(d.height, 540);
  EXPECT_NEAR(d.intrinsics().fx, 360.0, 1e-9);
  EXPECT_NEAR(d.fovyDeg(), 2 * std::atan(270.0 / 360.0) * 180 / M_PI, 1e-9);
  EXPECT_EQ(d.periodNs(), 50'000'000);
  const CameraSettings s = readYaml(
      "width: 360\nheight: 270\nfov_deg: 100\nexposure: {exposure_ms: 8, gain_db: 6}\n"
      "lighting: {scene_lights: false, onboard_light: {enabled: true, cutoff_deg: 20}}\n"
      "fog: {visibility_m: 7.5, model: gl}\n");
  EXPECT_EQ(s.width, 360);
  EXPECT_NEAR(s.intrinsics().fx, 180.0 / std::tan(50 * M_PI / 180), 1e-9);
  EXPECT_EQ(s.intrinsics().cx, 179.5);
  EXPECT_EQ(s.exposure.exposure_ms, 8);
  EXPECT_FALSE(s.lighting.scene_lights);
  EXPECT_TRUE(s.lighting.onboard.enabled);
  EXPECT_EQ(s.lighting.onboard.cutoff_deg, 20);
  EXPECT_EQ(s.fog.model, FogSettings::Model::kGl);
  EXPECT_NEAR(s.fog.beta(), 3.912 / 7.5, 1e-12);
}

TEST(CameraSettingsRead, WriteReadsBackTheSame) {
  CameraSettings s = readYaml(
      "width: 320\nheight: 200\nblur_subframes: 3\npitch_down_deg: 12\n"
      "exposure: {gain_db: 9, noise: false}\n"
      "lighting: {sky: 0.3, onboard_light: {enabled: true, exponent: 4}}\n"
      "fog: {visibility_m: 8, model: gl, airlight: 0.6}\n");
  const std::string written = writeYaml(s);
  const CameraSettings b = readYaml(written);
  EXPECT_EQ(b.width, 320);
  EXPECT_EQ(b.blur_subframes, 3);
  EXPECT_EQ(b.pitch_down_deg, 12);
  EXPECT_EQ(b.exposure.gain_db, 9);
  EXPECT_FALSE(b.exposure.noise);
  EXPECT_EQ(b.lighting.sky, 0.3);
  EXPECT_TRUE(b.lighting.onboard.enabled);
  EXPECT_EQ(b.lighting.onboard.exponent, 4);
  EXPECT_EQ(b.fog.model, FogSettings::Model::kGl);
  EXPECT_EQ(b.fog.airlight, 0.6);
  EXPECT_EQ(b.fog.visibility_m, 8);
}

TEST(CameraSettingsRead, AutoExposureAndAutoAirlightReadBack) {
  const CameraSettings d = readYaml("{}");
  EXPECT_FALSE(d.exposure.auto_exposure.enabled);  // fixed exposure unless asked
  EXPECT_FALSE(d.fog.airlight.has_value());        // from the illumination
  CameraSettings s = readYaml(
      "exposure: {exposure_ms: 10, auto: {enabled: true, target: 0.3, max_exposure_ms: 25, "
      "max_gain_db: 18, max_step_stops: 0.5}}\n"
      "fog: {visibility_m: 14, airlight: auto}\n");
  const std::string written = writeYaml(s);
  EXPECT_NE(written.find("airlight: auto"), std::string::npos);
  const CameraSettings b = readYaml(written);
  const AutoExposureSettings& a = b.exposure.auto_exposure;
  EXPECT_TRUE(a.enabled);
  EXPECT_EQ(a.target, 0.3);
  EXPECT_EQ(a.max_exposure_ms, 25);
  EXPECT_EQ(a.max_gain_db, 18);
  EXPECT_EQ(a.max_step_stops, 0.5);
  EXPECT_EQ(b.exposure.exposure_ms, 10);
  EXPECT_FALSE(b.fog.airlight.has_value());
}

TEST(CameraSettingsRead, ExtrinsicsOfAForwardCamera) {
  const CameraSettings s = readYaml("p_BC_B: [0.1, 0, 0.05]\npitch_down_deg: 30\n");
  const SensorExtrinsics e = s.extrinsics();
  // the optical axis z_C points forward and 30 degrees down in B; x_C to the right (-y_B)
  const Eigen::Vector3d z_B = e.q_BS * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(z_B.x(), std::cos(M_PI / 6), 1e-12);
  EXPECT_NEAR(z_B.z(), -std::sin(M_PI / 6), 1e-12);
  EXPECT_NEAR((e.q_BS * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  EXPECT_NEAR(e.p_BS_B.z(), 0.05, 1e-12);
}

TEST(CameraSettingsRead, BadSettingsGetClearErrors) {
  EXPECT_NE(errorOf("fog: {visibility_m: -3}").find("camera.fog.visibility_m"), std::string::npos);
  EXPECT_NE(errorOf("width: 0").find("camera.width"), std::string::npos);
  EXPECT_NE(errorOf("height: 0").find("camera.height"), std::string::npos);
  EXPECT_NE(errorOf("fov_deg: 180").find("camera.fov_deg"), std::string::npos);
  EXPECT_NE(errorOf("fov_deg: 200").find("(0, 180)"), std::string::npos);
  EXPECT_NE(errorOf("fog: {model: soup}").find("camera.fog.model"), std::string::npos);
  EXPECT_NE(errorOf("exposure: {exposure_ms: 0}").find("camera.exposure.exposure_ms"),
            std::string::npos);
  EXPECT_NE(errorOf("exposure: {exposure_ms: 60}").find("frame period"), std::string::npos);
  EXPECT_NE(errorOf("lighting: {onboard_light: {cutoff_deg: 95}}").find("cutoff_deg"),
            std::string::npos);
  EXPECT_NE(errorOf("resolution: 3").find("'camera.resolution' is not a known key"),
            std::string::npos);
  // auto-exposure: the key and the allowed range
  for (const char* bad : {"0", "1", "1.5", "-0.2"}) {
    const std::string e = errorOf(std::string("exposure: {auto: {target: ") + bad + "}}");
    EXPECT_NE(e.find("camera.exposure.auto.target"), std::string::npos) << e;
    EXPECT_NE(e.find("(0, 1)"), std::string::npos) << e;
  }
  const std::string too_long = errorOf("exposure: {auto: {enabled: true, max_exposure_ms: 60}}");
  EXPECT_NE(too_long.find("camera.exposure.auto.max_exposure_ms"), std::string::npos) << too_long;
  EXPECT_NE(too_long.find("50 ms] (the frame period"), std::string::npos) << too_long;
  EXPECT_NE(errorOf("rate_hz: 40\nexposure: {auto: {max_exposure_ms: 30}}").find("25 ms]"),
            std::string::npos);
  EXPECT_EQ(errorOf("rate_hz: 40\nexposure: {auto: {max_exposure_ms: 25}}"), "");
  const std::string negative = errorOf("exposure: {auto: {max_gain_db: -3}}");
  EXPECT_NE(negative.find("camera.exposure.auto.max_gain_db"), std::string::npos) << negative;
  EXPECT_NE(negative.find("[0, 48]"), std::string::npos) << negative;
  EXPECT_NE(errorOf("exposure: {auto: {speed: 2}}").find("'camera.exposure.auto.speed' is not a known key"),
            std::string::npos);
  EXPECT_NE(errorOf("fog: {airlight: bright}").find("camera.fog.airlight"), std::string::npos);
  EXPECT_NE(errorOf("fog: {airlight: 1.5}").find("[0, 1]"), std::string::npos);
  // every problem at once, with its line
  const std::string all = errorOf("width: 0\nfov_deg: 190\n");
  EXPECT_NE(all.find("camera.yaml:1:"), std::string::npos);
  EXPECT_NE(all.find("camera.yaml:2:"), std::string::npos);
}

}  // namespace
}  // namespace rvio::sensors
