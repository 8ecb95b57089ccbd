// Tests for sensors/src/camera/camera_auto_exposure.cpp, the auto-exposure and gain controller:
// it reaches its target after a step change of the scene's brightness within N frames, never
// leaves its limits, moves at most its step per frame, uses exposure before gain, and keeps a
// bright spot on black unclipped.
#include "rvio/sensors/camera/camera_auto_exposure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rvio/sensors/camera/camera_image_model.h"

namespace rvio::sensors {
namespace {

constexpr int kFramesToSettle = 8;  // N: frames after a step change until the level is on target

// a textured scene: radiance `scale` times a ramp over [0.2, 1.8] (mean `scale`)
cv::Mat scene(double scale) {
  cv::Mat r(60, 80, CV_32FC1);
  for (int v = 0; v < r.rows; ++v) {
    for (int u = 0; u < r.cols; ++u) r.at<float>(v, u) = static_cast<float>(scale * (0.2 + 1.6 * u / 79.0));
  }
  return r;
}

ExposureSettings autoExposure() {
  ExposureSettings e;  // starts at 5 ms, 0 dB
  e.auto_exposure.enabled = true;
  e.auto_exposure.target = 0.35;
  e.auto_exposure.max_exposure_ms = 20;
  e.auto_exposure.max_gain_db = 24;
  e.auto_exposure.max_step_stops = 1;
  return e;
}

struct StepChange {
  const char* name;
  double before, after;  // scene brightness (mean radiance) before and after frame 30
  bool reachable;        // the target is within exposure x gain's range after the step
};

class CameraAutoExposure : public ::testing::TestWithParam<StepChange> {};

TEST_P(CameraAutoExposure, ReachesTheTargetWithinNFramesAndKeepsItsLimits) {
  const StepChange& c = GetParam();
  const ExposureSettings start = autoExposure();
  const AutoExposureSettings& lim = start.auto_exposure;
  AutoExposure ae(start);
  const RandomStream rng(5, "cam0.noise");
  double last_sensitivity = 0;
  int on_target_since = -1;
  for (int k = 0; k < 60; ++k) {
    const ExposureSettings& e = ae.current();
    // the limits, every frame
    ASSERT_GE(e.exposure_ms, AutoExposureSettings::kMinExposureMs) << "frame " << k;
    ASSERT_LE(e.exposure_ms, lim.max_exposure_ms) << "frame " << k;
    ASSERT_GE(e.gain_db, 0.0) << "frame " << k;
    ASSERT_LE(e.gain_db, lim.max_gain_db) << "frame " << k;
    // gain only once the exposure is at its limit
    if (e.gain_db > 0) {
      ASSERT_DOUBLE_EQ(e.exposure_ms, lim.max_exposure_ms) << "frame " << k;
    }
    const double sensitivity = e.exposure_ms * std::pow(10.0, e.gain_db / 20.0);
    if (k > 0) {
      ASSERT_LE(std::abs(std::log2(sensitivity / last_sensitivity)), lim.max_step_stops + 1e-9)
          << "frame " << k;
    }
    last_sensitivity = sensitivity;
    const cv::Mat img = exposeImage(scene(k < 30 ? c.before : c.after), e, rng, k);
    const double level = AutoExposure::level(img, e.black_level_dn);
    if (k >= 30) {
      const bool on = std::abs(level - lim.target) <= 0.1 * lim.target;
      if (on && on_target_since < 0) on_target_since = k;
      if (on_target_since >= 0 && c.reachable) {
        EXPECT_TRUE(on) << "left the target at frame " << k << ": level " << level;
      }
    }
    if (k == 29) {
      ASSERT_NEAR(level, lim.target, 0.1 * lim.target) << "not settled before the step";
    }
    ae.update(img);
  }
  if (c.reachable) {
    ASSERT_GE(on_target_since, 30);
    EXPECT_LE(on_target_since - 30, kFramesToSettle);
  } else if (c.after < c.before) {  // too dark: all it has, and no more
    EXPECT_EQ(on_target_since, -1);
    EXPECT_DOUBLE_EQ(ae.current().exposure_ms, lim.max_exposure_ms);
    EXPECT_DOUBLE_EQ(ae.current().gain_db, lim.max_gain_db);
  } else {  // too bright: the shortest exposure, no gain
    EXPECT_EQ(on_target_since, -1);
    EXPECT_DOUBLE_EQ(ae.current().exposure_ms, AutoExposureSettings::kMinExposureMs);
    EXPECT_DOUBLE_EQ(ae.current().gain_db, 0.0);
  }
}

// at 5 ms and 0 dB a radiance of 0.35 fills the target; the range is 0.02 ms .. 20 ms x 24 dB
INSTANTIATE_TEST_SUITE_P(
    StepChanges, CameraAutoExposure,
    ::testing::Values(StepChange{"SixteenTimesDarker", 0.3, 0.3 / 16, true},
                      StepChange{"SixteenTimesBrighter", 0.02, 0.32, true},
                      StepChange{"FromDaylightToNearDarkness", 0.5, 0.01, true},
                      StepChange{"IntoDarknessBeyondTheGain", 0.1, 1e-4, false},
                      StepChange{"IntoGlareBeyondTheShortestExposure", 0.3, 300, false}),
    [](const ::testing::TestParamInfo<StepChange>& info) { return std::string(info.param.name); });

TEST(CameraAutoExposureLimits, StartIsClampedAndGlareShortensTheExposureToItsFloor) {
  ExposureSettings e = autoExposure();
  e.exposure_ms = 40;  // beyond max_exposure_ms
  e.gain_db = 30;      // beyond max_gain_db
  AutoExposure ae(e);
  EXPECT_DOUBLE_EQ(ae.current().exposure_ms, 20.0);
  EXPECT_DOUBLE_EQ(ae.current().gain_db, 24.0);
  const cv::Mat white(10, 10, CV_8UC1, cv::Scalar(255));
  for (int k = 0; k < 40; ++k) ae.update(white);
  EXPECT_DOUBLE_EQ(ae.current().gain_db, 0.0);
  EXPECT_DOUBLE_EQ(ae.current().exposure_ms, AutoExposureSettings::kMinExposureMs);
}

TEST(CameraAutoExposureLimits, ABrightSpotOnBlackEndsUnclippedAndSteady) {
  // the onboard light's glow in a dark fog: 15 % of the frame lit, the rest black; the mean
  // target is out of reach without clipping the spot
  cv::Mat spot(60, 80, CV_32FC1, cv::Scalar(0.0f));
  spot(cv::Rect(0, 0, 80, 9)).setTo(0.05f);
  AutoExposure ae(autoExposure());
  const RandomStream rng(6, "cam0.noise");
  std::vector<double> sensitivity;
  cv::Mat img;
  for (int k = 0; k < 40; ++k) {
    const ExposureSettings& e = ae.current();
    sensitivity.push_back(e.exposure_ms * std::pow(10.0, e.gain_db / 20.0));
    img = exposeImage(spot, e, rng, k);
    ae.update(img);
  }
  const double hi = AutoExposure::highlight(img, 2.0);
  EXPECT_LT(hi, 0.98) << "the spot is clipped";
  EXPECT_GT(hi, 0.8) << "the spot is left dark";
  for (size_t k = 30; k < sensitivity.size(); ++k) EXPECT_EQ(sensitivity[k], sensitivity[29]) << k;
}

TEST(CameraAutoExposureLimits, HighlightIsTheNinetyNinthPercentile) {
  cv::Mat img(10, 100, CV_8UC1, cv::Scalar(2));
  img(cv::Rect(0, 0, 2, 10)).setTo(200);  // the brightest 2 %
  EXPECT_NEAR(AutoExposure::highlight(img, 2.0), 198.0 / 253.0, 1e-12);
  img(cv::Rect(0, 0, 2, 10)).setTo(2);
  img(cv::Rect(0, 0, 1, 5)).setTo(255);  // 0.5 %: not a highlight
  EXPECT_EQ(AutoExposure::highlight(img, 2.0), 0.0);
}

TEST(CameraAutoExposureLimits, LevelIsTheMeanAboveBlack) {
  const cv::Mat img(4, 4, CV_8UC1, cv::Scalar(2 + 253 / 2));
  EXPECT_NEAR(AutoExposure::level(img, 2.0), 126.0 / 253.0, 1e-12);
  EXPECT_EQ(AutoExposure::level(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), 2.0), 0.0);
}

}  // namespace
}  // namespace rvio::sensors
