// The camera's image model (no rendering): noise statistics, exposure and gain, Koschmieder fog,
// sub-frame averaging, settings validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rvio/config/yaml_config.h"
#include "rvio/sensors/camera/camera_image_model.h"
#include "rvio/sensors/camera/camera_settings.h"

namespace rvio::sensors {
namespace {

TEST(CameraNoise, FlatPatchStdMatchesShotPlusReadNoise) {
  const RandomStream rng(11, "cam0.noise");
  for (const double gain_db : {0.0, 12.0, 24.0}) {
    for (const double r : {0.02, 0.1, 0.3}) {
      ExposureSettings e;
      e.gain_db = gain_db;
      e.black_level_dn = 10;  // keep the mean off the clamp at 0
      const cv::Mat flat(200, 200, CV_32FC1, cv::Scalar(r));
      const cv::Mat img = exposeImage(flat, e, rng, 3);
      cv::Scalar mean, std;
      cv::meanStdDev(img, mean, std);
      const double expected_mean = e.black_level_dn + e.dnPerElectron() * r * e.electronsPerUnit();
      if (expected_mean + 3 * e.noiseStdDn(r) > 250) continue;  // saturated: not a flat patch
      // rounding to integers adds a uniform error of variance 1/12
      const double expected_std = std::sqrt(std::pow(e.noiseStdDn(r), 2) + 1.0 / 12.0);
      EXPECT_NEAR(std[0], expected_std, 0.1 * expected_std) << "gain " << gain_db << " r " << r;
      EXPECT_NEAR(mean[0], expected_mean, 0.05 + 0.02 * expected_std);
    }
  }
}

TEST(CameraNoise, HandComputedStdAndExposureScaling) {
  ExposureSettings e;  // 10000 e- well, 5 e- read noise, 5 ms reference
  e.exposure_ms = 10;
  e.gain_db = 20;  // x10
  // r = 0.1 at twice the reference exposure: 2000 e-; sigma = sqrt(2000 + 25) e- = 45.0 e-
  EXPECT_NEAR(e.electronsPerUnit() * 0.1, 2000.0, 1e-9);
  EXPECT_NEAR(e.dnPerElectron(), 10 * 255.0 / 10000.0, 1e-12);
  EXPECT_NEAR(e.noiseStdDn(0.1), 0.255 * std::sqrt(2025.0), 1e-9);
  e.noise = false;
  const cv::Mat flat(4, 4, CV_32FC1, cv::Scalar(0.1));
  const cv::Mat img = exposeImage(flat, e, RandomStream(1, "x"), 0);
  EXPECT_EQ(img.at<uint8_t>(0, 0), 255);  // 2 + 0.255 * 2000 = 512 DN: saturated
  e.gain_db = 0;  // 2 + 0.0255 * 2000 = 53
  EXPECT_EQ(exposeImage(flat, e, RandomStream(1, "x"), 0).at<uint8_t>(2, 2), 53);
}

TEST(CameraNoise, DarknessGivesANoisyDarkImage) {
  ExposureSettings e;
  e.gain_db = 24;
  const cv::Mat black(100, 100, CV_32FC1, cv::Scalar(0.0));
  const cv::Mat img = exposeImage(black, e, RandomStream(5, "cam0.noise"), 0);
  cv::Scalar mean, std;
  cv::meanStdDev(img, mean, std);
  EXPECT_NEAR(mean[0], e.black_level_dn, 0.5);
  EXPECT_GT(std[0], 0.5 * e.noiseStdDn(0.0));
  double lo, hi;
  cv::minMaxLoc(img, &lo, &hi);
  EXPECT_LT(hi, 20);  // noise alone never reaches a FAST threshold of 20 above its neighbours
}

TEST(CameraNoise, FramesAndSeedsGiveIndependentNoise) {
  ExposureSettings e;
  const cv::Mat flat(50, 50, CV_32FC1, cv::Scalar(0.3));
  const RandomStream a(1, "cam0.noise"), b(2, "cam0.noise");
  const cv::Mat f0 = exposeImage(flat, e, a, 0);
  EXPECT_EQ(cv::norm(f0, exposeImage(flat, e, a, 0), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(f0, exposeImage(flat, e, a, 1), cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(f0, exposeImage(flat, e, b, 0), cv::NORM_L1), 0.0);
}

TEST(CameraFog, KoschmiederByHand) {
  FogSettings fog;
  fog.visibility_m = 10.0;
  fog.airlight = 0.5;
  cv::Mat r(1, 4, CV_32FC1);
  r.at<float>(0, 0) = 1.0f;
  r.at<float>(0, 1) = 1.0f;
  r.at<float>(0, 2) = 0.0f;
  r.at<float>(0, 3) = 0.2f;
  cv::Mat d(1, 4, CV_32FC1);
  d.at<float>(0, 0) = 0.0f;
  d.at<float>(0, 1) = 10.0f;
  d.at<float>(0, 2) = 5.0f;
  d.at<float>(0, 3) = std::numeric_limits<float>::infinity();
  applyDepthFog(r, d, fog);
  EXPECT_NEAR(r.at<float>(0, 0), 1.0, 1e-6);
  const double t10 = std::exp(-3.912);  // 2 % at the visibility
  EXPECT_NEAR(r.at<float>(0, 1), 1.0 * t10 + 0.5 * (1 - t10), 1e-6);
  const double t5 = std::exp(-3.912 * 0.5);
  EXPECT_NEAR(r.at<float>(0, 2), 0.5 * (1 - t5), 1e-6);
  EXPECT_NEAR(r.at<float>(0, 3), 0.5, 1e-6);
}

TEST(CameraFog, RangeFromDepthAddsTheOffAxisFactor) {
  PinholeIntrinsics k;  // 720x540, f 360
  cv::Mat z(540, 720, CV_32FC1, cv::Scalar(2.0f));
  const cv::Mat d = rangeFromDepth(z, k);
  EXPECT_NEAR(d.at<float>(269, 359), 2.0 * std::sqrt(1 + 0.25 * 0.25 / (360.0 * 360.0) * 2), 1e-5);
  const double x = (719 - k.cx) / k.fx, y = (0 - k.cy) / k.fy;
  EXPECT_NEAR(d.at<float>(0, 719), 2.0 * std::sqrt(1 + x * x + y * y), 1e-5);
}

TEST(CameraBlur, AverageOfSubframes) {
  const cv::Mat a(2, 2, CV_32FC1, cv::Scalar(0.2)), b(2, 2, CV_32FC1, cv::Scalar(0.6));
  EXPECT_NEAR(averageFrames({a, b}).at<float>(1, 1), 0.4, 1e-6);
  EXPECT_THROW(averageFrames({}), std::invalid_argument);
}

CameraSettings readYaml(const std::string& text) {
  config::Diagnostics diag("camera.yaml");
  const YAML::Node root = config::parseYamlString(text, diag);
  config::MapReader r(root, "camera", diag);
  const CameraSettings s = CameraSettings::read(r);
  diag.throwIfAny();
  return s;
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
  YAML::Emitter out;
  out << YAML::BeginMap;
  s.write(out);
  out << YAML::EndMap;
  const CameraSettings b = readYaml(out.c_str());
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
  EXPECT_NE(errorOf("resolution: 3").find("'camera.resolution' is not a known key"), std::string::npos);
  // every problem at once, with its line
  const std::string all = errorOf("width: 0\nfov_deg: 190\n");
  EXPECT_NE(all.find("camera.yaml:1:"), std::string::npos);
  EXPECT_NE(all.find("camera.yaml:2:"), std::string::npos);
}

}  // namespace
}  // namespace rvio::sensors
