// Tests for sensors/src/camera/camera_image_model.cpp, the camera's image model (no rendering):
// noise statistics, exposure and gain, Koschmieder fog and its airlight from the illumination, the
// onboard light's glow against the single-scattering integral, sub-frame averaging.
#include "rvio/sensors/camera/camera_image_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "rvio/sensors/camera/camera_settings.h"

namespace rvio::sensors {
namespace {

// A flat patch of relative irradiance r (`signal`, 1 fills the well at the reference exposure) at
// a sensor gain.
struct FlatPatch {
  const char* name;
  double gain_db;
  double signal;
};

class CameraNoiseOfAFlatPatch : public ::testing::TestWithParam<FlatPatch> {};

TEST_P(CameraNoiseOfAFlatPatch, StdMatchesShotPlusReadNoise) {
  const RandomStream rng(11, "cam0.noise");
  const double r = GetParam().signal;
  ExposureSettings e;
  e.gain_db = GetParam().gain_db;
  e.black_level_dn = 10;  // keep the mean off the clamp at 0
  const cv::Mat flat(200, 200, CV_32FC1, cv::Scalar(r));
  const cv::Mat img = exposeImage(flat, e, rng, 3);
  cv::Scalar mean, std;
  cv::meanStdDev(img, mean, std);
  const double expected_mean = e.black_level_dn + e.dnPerElectron() * r * e.electronsPerUnit();
  ASSERT_LE(expected_mean + 3 * e.noiseStdDn(r), 250) << "saturated: not a flat patch";
  // rounding to integers adds a uniform error of variance 1/12
  const double expected_std = std::sqrt(std::pow(e.noiseStdDn(r), 2) + 1.0 / 12.0);
  EXPECT_NEAR(std[0], expected_std, 0.1 * expected_std);
  EXPECT_NEAR(mean[0], expected_mean, 0.05 + 0.02 * expected_std);
}

// Gains 0, 12 and 24 dB with r = 0.02, 0.1 and 0.3, less those that saturate (12 dB at 0.3,
// 24 dB at 0.1 and 0.3).
INSTANTIATE_TEST_SUITE_P(GainsAndSignals,
                         CameraNoiseOfAFlatPatch,
                         ::testing::Values(FlatPatch{"Gain0dBSignal2pc", 0.0, 0.02},
                                           FlatPatch{"Gain0dBSignal10pc", 0.0, 0.1},
                                           FlatPatch{"Gain0dBSignal30pc", 0.0, 0.3},
                                           FlatPatch{"Gain12dBSignal2pc", 12.0, 0.02},
                                           FlatPatch{"Gain12dBSignal10pc", 12.0, 0.1},
                                           FlatPatch{"Gain24dBSignal2pc", 24.0, 0.02}),
                         [](const ::testing::TestParamInfo<FlatPatch>& info) {
                           return std::string(info.param.name);
                         });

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

TEST(CameraFog, HorizonRadianceOfTheIllumination) {
  // a white surface under a uniform radiance L shows L, as an infinite fog lit by it
  EXPECT_DOUBLE_EQ(horizonRadiance({0.3, 0.0, 0.0}), 0.3);
  // a directional beam: E / 4π against the E / π of a white surface facing it
  EXPECT_DOUBLE_EQ(horizonRadiance({0.0, 0.4, 0.0}), 0.1);
  // the sky's half of the sphere
  EXPECT_DOUBLE_EQ(horizonRadiance({0.0, 0.0, 0.8}), 0.4);
  // the dusk (ambient 0.04, headlight 0.05, sky 0.15) without scene lights
  EXPECT_NEAR(horizonRadiance({0.04, 0.05, 0.15}), 0.1275, 1e-12);
  EXPECT_DOUBLE_EQ(horizonRadiance({}), 0.0);
}

TEST(CameraFog, UniformFogWithNoLightIsBlackPlusNoise) {
  FogSettings fog;
  fog.visibility_m = 3.0;
  PinholeIntrinsics k;  // 720x540
  const FogScattering scattering(fog, OnboardLightSettings{}, k);  // onboard light off
  EXPECT_FALSE(scattering.hasGlow());
  // black surfaces at 0.5-20 m and open sky, all in the fog
  cv::Mat radiance(k.height, k.width, CV_32FC1, cv::Scalar(0.0f)), range(radiance.size(), CV_32FC1);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      range.at<float>(v, u) = u < 40 ? std::numeric_limits<float>::infinity() : 0.5f + 0.03f * v;
    }
  }
  scattering.apply(radiance, range, horizonRadiance({}));
  EXPECT_EQ(cv::countNonZero(radiance), 0);
  ExposureSettings e;
  e.exposure_ms = 20;
  e.gain_db = 24;
  const cv::Mat img = exposeImage(radiance, e, RandomStream(3, "cam0.noise"), 0);
  cv::Scalar mean, std;
  cv::meanStdDev(img, mean, std);
  // read noise only: 5 e- at 0.41 DN/e- about the black level (2 DN), clamped at 0
  EXPECT_NEAR(std[0], e.noiseStdDn(0.0), 0.25 * e.noiseStdDn(0.0));
  EXPECT_NEAR(mean[0], e.black_level_dn, 0.3);
}

// The onboard light's glow against the single-scattering integral done here by brute force in
// 3-D: the light at the camera looking along z, a point x = s ω on the pixel's ray gets the
// irradiance π I spot(ψ) / (a0 + a2 |x|²) e^{-β|x|} with ψ the angle of x off the axis (GL's
// spot cos(ψ)^n with a soft edge), scatters β / 4π of it towards the camera, attenuated by e^{-βs} on the way back.
struct GlowCase {
  const char* name;
  double visibility_m;
  int u, v;        // pixel of a 720x540 camera (90° horizontal)
  double range_m;  // surface range (inf: open)
};

class CameraOnboardGlow : public ::testing::TestWithParam<GlowCase> {};

double bruteForceGlow(const PinholeIntrinsics& k, const OnboardLightSettings& o, double beta,
                      int u, int v, double range_m) {
  const Eigen::Vector3d omega = Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0).normalized();
  const double end = std::isfinite(range_m) ? range_m : 30.0 / beta;
  const int n = 400000;
  const double h = end / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = (i + 0.5) * h * omega;
    const double d = x.norm();
    const double psi = std::acos(x.z() / d), cutoff = o.cutoff_deg * M_PI / 180.0;
    if (psi >= cutoff) continue;
    // GL's spot cos(ψ)^n, faded by a smoothstep over the outer fifth of the cone
    const double edge = std::min(1.0, (cutoff - psi) / (0.2 * cutoff));
    const double spot = std::pow(std::cos(psi), o.exponent) * edge * edge * (3 - 2 * edge);
    const double irradiance = M_PI * o.intensity * spot /
                              (0.25 + o.attenuation_quadratic * d * d) * std::exp(-beta * d);
    sum += h * beta / (4.0 * M_PI) * irradiance * std::exp(-beta * (i + 0.5) * h);
  }
  return sum;
}

TEST_P(CameraOnboardGlow, MatchesTheSingleScatteringIntegral) {
  const GlowCase& c = GetParam();
  FogSettings fog;
  fog.visibility_m = c.visibility_m;
  OnboardLightSettings o;
  o.enabled = true;
  o.attenuation_quadratic = 0.7;
  o.exponent = 6;
  PinholeIntrinsics k;
  const FogScattering scattering(fog, o, k);
  const double expected = bruteForceGlow(k, o, fog.beta(), c.u, c.v, c.range_m);
  // the stated tolerance: 0.2 % of the glow (a tabulated integral in steps <= 1 cm)
  EXPECT_NEAR(scattering.glow(c.u, c.v, c.range_m), expected, 2e-3 * expected + 1e-9);
  // and through apply(): a black surface, no other light
  cv::Mat radiance(k.height, k.width, CV_32FC1, cv::Scalar(0.0f));
  const cv::Mat range(k.height, k.width, CV_32FC1, cv::Scalar(static_cast<float>(c.range_m)));
  scattering.apply(radiance, range, 0.0);
  EXPECT_NEAR(radiance.at<float>(c.v, c.u), expected, 2e-3 * expected + 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    FogsPixelsRanges, CameraOnboardGlow,
    ::testing::Values(GlowCase{"Dusk14mAxisOpen", 14.0, 360, 270, INFINITY},
                      GlowCase{"Dusk14mAxisWallAt2m", 14.0, 360, 270, 2.0},
                      GlowCase{"Dusk14mOffAxis20degWallAt6m", 14.0, 491, 270, 6.0},
                      GlowCase{"Dense1p5mAxisWallAt0p8m", 1.5, 359, 269, 0.8},
                      GlowCase{"Dense1p5mCornerOutsideTheCone", 1.5, 0, 0, INFINITY},
                      GlowCase{"Dusk14mInTheSoftEdge28degOpen", 14.0, 551, 270, INFINITY},
                      GlowCase{"Light100mOffAxis25degOpen", 100.0, 360, 102, INFINITY}),
    [](const ::testing::TestParamInfo<GlowCase>& info) { return std::string(info.param.name); });

TEST(CameraOnboardGlow, FallsOffWithTheSurfaceDistanceAndTheConeAngle) {
  FogSettings fog;
  fog.visibility_m = 14;
  OnboardLightSettings o;
  o.enabled = true;
  PinholeIntrinsics k;
  const FogScattering s(fog, o, k);
  // more fog in front of a farther surface, saturating with the light's 1 / d² reach
  const double g1 = s.glow(360, 270, 1.0), g3 = s.glow(360, 270, 3.0), g10 = s.glow(360, 270, 10.0);
  EXPECT_LT(g1, g3);
  EXPECT_LT(g3 - g1, g1);
  EXPECT_LT(g10 - g3, 0.2 * g3);
  EXPECT_NEAR(s.glow(360, 270, INFINITY), g10, 0.05 * g10);
  // dimmer off the axis, none outside the 30° cone
  EXPECT_LT(s.glow(560, 270, INFINITY), 0.5 * g10);
  EXPECT_EQ(s.glow(719, 270, INFINITY), 0.0);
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

}  // namespace
}  // namespace rvio::sensors
