// Tests for sim/src/render/camera_imager.cpp, the rendered camera: projection and depth against the
// intrinsics, determinism, darkness and the onboard light, fog contrast against Koschmieder's law.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "rvio/scenes/scene.h"
#include "rvio/sim/render/camera_imager.h"
#include "support/camera_rig.h"

namespace rvio {
namespace {

using sensors::CameraSettings;

// a black void; markers glow (emission) so lighting does not matter
scenes::SceneXml voidScene() {
  scenes::SceneXml s;
  s.assets = R"(<material name="glow" rgba="1 1 1 1" emission="1"/>
<material name="dim" rgba="0.2 0.2 0.2 1" emission="1"/>)";
  s.extent_m = 10;
  return s;
}

CameraSettings darkNoiseless() {
  CameraSettings c;
  c.lighting.ambient = c.lighting.headlight = 0;
  c.lighting.sky = 0;
  c.exposure.noise = false;
  c.exposure.black_level_dn = 0;
  return c;
}

TEST(CameraRender, MarkerProjectsAtThePixelTheIntrinsicsPredict) {
  // spheres at known camera-frame points; the centroid of each blob is its projection
  const std::vector<Eigen::Vector3d> points_C = {
      {0, 0, 4}, {1.2, -0.7, 4}, {-2.5, 1.5, 5}, {3.0, 2.0, 3.5}, {-0.4, -1.2, 2.5}};
  const Eigen::Vector3d p_IC(0, 0, 2);
  const Eigen::Matrix3d R_IC = test::CameraRig::forwardRotation();
  std::string markers;
  for (size_t i = 0; i < points_C.size(); ++i) {
    const Eigen::Vector3d p = p_IC + R_IC * points_C[i];
    markers += "<geom name=\"m" + std::to_string(i) + "\" type=\"sphere\" size=\"0.03\" pos=\"" +
               std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) +
               "\" material=\"glow\" user=\"1\"/>";
  }
  test::CameraRig rig(voidScene(), markers);
  rig.setPose(p_IC, R_IC);
  CameraSettings cs = darkNoiseless();
  cs.width = 720;
  cs.height = 540;
  sim::CameraImager cam(rig.model(), "cam0", cs, 1);
  const cv::Mat img = cam.renderImage(rig.data(), 0);
  const PinholeIntrinsics k = cam.intrinsics();
  EXPECT_DOUBLE_EQ(k.cx, 359.5);
  EXPECT_DOUBLE_EQ(k.fx, 360.0);
  for (const Eigen::Vector3d& pc : points_C) {
    const double u = k.fx * pc.x() / pc.z() + k.cx, v = k.fy * pc.y() / pc.z() + k.cy;
    // centroid in a window around the prediction
    const cv::Rect win(static_cast<int>(u) - 15, static_cast<int>(v) - 15, 31, 31);
    const cv::Moments mo = cv::moments(img(win & cv::Rect(0, 0, img.cols, img.rows)));
    ASSERT_GT(mo.m00, 0) << "no marker near (" << u << ", " << v << ")";
    const double mu = win.x + mo.m10 / mo.m00, mv = win.y + mo.m01 / mo.m00;
    EXPECT_NEAR(mu, u, 0.3) << "marker at " << pc.transpose();
    EXPECT_NEAR(mv, v, 0.3) << "marker at " << pc.transpose();
  }
}

TEST(CameraRender, DepthBufferConvertsToMetricDepth) {
  // a wall perpendicular to the optical axis at x = 5 m in front of the camera at x = 0
  test::CameraRig rig(voidScene(),
                      "<geom name=\"wall\" type=\"box\" size=\"0.1 20 20\" pos=\"5.1 0 0\" "
                      "material=\"dim\" user=\"1\"/>"
                      "<geom name=\"near\" type=\"box\" size=\"0.05 0.3 0.3\" pos=\"1.55 -1 0\" "
                      "material=\"glow\" user=\"1\"/>");
  rig.lookAlongX({0, 0, 0});
  sim::CameraImager cam(rig.model(), "cam0", darkNoiseless(), 1);
  cam.renderRadiance(rig.data());
  const cv::Mat& z = cam.lastRender().depth_m;
  const cv::Mat& range = cam.lastRange();
  const PinholeIntrinsics k = cam.intrinsics();
  int checked = 0;
  for (int v = 0; v < z.rows; v += 7) {
    for (int u = 0; u < z.cols; u += 7) {
      const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
      // the near box: x_C = 1 m to the right (world -y), front face at 1.5 m
      const bool on_near = std::abs(x * 1.5 - 1.0) < 0.25 && std::abs(y * 1.5) < 0.25;
      const bool near_edge = std::abs(x * 1.5 - 1.0) < 0.35 && std::abs(y * 1.5) < 0.35;
      if (near_edge && !on_near) continue;
      const double expected = on_near ? 1.5 : 5.0;
      ASSERT_NEAR(z.at<float>(v, u), expected, 0.01 * expected) << "pixel " << u << "," << v;
      ASSERT_NEAR(range.at<float>(v, u), expected * std::sqrt(1 + x * x + y * y), 0.01 * expected);
      ++checked;
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(CameraRender, SameSeedSameBytesOtherSeedOtherNoise) {
  scenes::SceneSpec spec{"forest", 3, {{"trees", 80}, {"clutter", 40}, {"size_m", 40}}};
  test::CameraRig rig(scenes::generateScene(spec));
  rig.lookAlongX({0, 0.3, 1.5});
  CameraSettings cs;
  cs.width = 360;
  cs.height = 270;
  const cv::Mat a = sim::CameraImager(rig.model(), "cam0", cs, 42).renderImage(rig.data(), 5);
  const cv::Mat b = sim::CameraImager(rig.model(), "cam0", cs, 42).renderImage(rig.data(), 5);
  const cv::Mat c = sim::CameraImager(rig.model(), "cam0", cs, 43).renderImage(rig.data(), 5);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
  // and the scene itself regenerates identically
  test::CameraRig rig2(scenes::generateScene(spec));
  rig2.lookAlongX({0, 0.3, 1.5});
  const cv::Mat d = sim::CameraImager(rig2.model(), "cam0", cs, 42).renderImage(rig2.data(), 5);
  EXPECT_EQ(cv::norm(a, d, cv::NORM_INF), 0.0);
}

// 360x270, every light off, a long exposure (20 ms) at a high gain, noise on
CameraSettings allLightsOff(double gain_db) {
  CameraSettings cs;
  cs.width = 360;
  cs.height = 270;
  cs.exposure.exposure_ms = 20;
  cs.exposure.gain_db = gain_db;
  cs.lighting.ambient = cs.lighting.headlight = cs.lighting.sky = 0;
  cs.lighting.scene_lights = false;
  return cs;
}

int fastCorners(const cv::Mat& img, std::vector<cv::KeyPoint>* out = nullptr) {
  std::vector<cv::KeyPoint> kps;
  cv::FAST(img, kps, 20, true);
  if (out) *out = kps;
  return static_cast<int>(kps.size());
}

TEST(CameraRender, DarknessHasNoCornersAndTheOnboardLightOnlyNearOnes) {
  test::CameraRig rig(scenes::generateScene({"indoor", 1, {}}));
  // in a room of the level, looking along a row of doors
  rig.lookAlongX({3.5, 3.0, 1.4});
  CameraSettings cs = allLightsOff(12);  // the camera gives all it has
  sim::CameraImager dark(rig.model(), "cam0", cs, 7);
  const cv::Mat night = dark.renderImage(rig.data(), 0);
  EXPECT_EQ(fastCorners(night), 0);
  EXPECT_GT(cv::mean(night)[0], 0.5);  // noisy, not clean black
  cv::Scalar mean, std;
  cv::meanStdDev(night, mean, std);
  EXPECT_GT(std[0], 0.5);

  cs.lighting.onboard.enabled = true;
  sim::CameraImager lit(rig.model(), "cam0", cs, 7);
  std::vector<cv::KeyPoint> kps;
  const int n = fastCorners(lit.renderImage(rig.data(), 0), &kps);
  EXPECT_GT(n, 20);
  const cv::Mat& range = lit.lastRange();
  int near = 0;
  for (const auto& kp : kps) {
    const float d = range.at<float>(cvRound(kp.pt.y), cvRound(kp.pt.x));
    near += d < 6.0f;
  }
  EXPECT_GE(near, 0.95 * n) << "corners beyond the reach of the onboard light";
}

TEST(CameraRender, FogContrastFallsToTwoPercentAtTheVisibility) {
  // a black/white target board facing the camera at distance d
  const double visibility = 12.0;
  std::vector<double> ratios;
  for (const double d : {1.0, 3.0, 6.0, 9.0, 12.0}) {
    const std::string x = std::to_string(d + 0.05);
    test::CameraRig rig(voidScene(),
                        "<geom name=\"white\" type=\"box\" size=\"0.05 1 1.5\" pos=\"" + x +
                            " 1 0\" material=\"glow\" user=\"1\"/><geom name=\"black\" "
                            "type=\"box\" size=\"0.05 1 1.5\" pos=\"" + x +
                            " -1 0\" material=\"dim\" user=\"1\"/>");
    rig.lookAlongX({0, 0, 0});
    CameraSettings cs = darkNoiseless();
    cs.width = 360;
    cs.height = 270;
    const auto contrast = [&](const CameraSettings& s) {
      sim::CameraImager cam(rig.model(), "cam0", s, 1);
      const cv::Mat r = cam.renderRadiance(rig.data());
      // centre patches of each half, a few pixels wide (the board spans > 10 px at 12 m)
      const double cx = cam.intrinsics().cx, cy = cam.intrinsics().cy, f = cam.intrinsics().fx;
      const int du = std::max(2, static_cast<int>(0.2 * f / d));
      const int uw = static_cast<int>(cx - f * 0.5 / d), ub = static_cast<int>(cx + f * 0.5 / d);
      const double white = cv::mean(r(cv::Rect(uw - du, static_cast<int>(cy) - du, 2 * du, 2 * du)))[0];
      const double black = cv::mean(r(cv::Rect(ub - du, static_cast<int>(cy) - du, 2 * du, 2 * du)))[0];
      return white - black;
    };
    const double clear = contrast(cs);
    ASSERT_GT(clear, 0.5);
    cs.fog.visibility_m = visibility;
    ratios.push_back(contrast(cs) / clear);
  }
  for (size_t i = 1; i < ratios.size(); ++i) EXPECT_LT(ratios[i], ratios[i - 1]);
  EXPECT_NEAR(ratios.back(), 0.02, 0.004);  // e^{-3.912} at the visibility distance
  // at 1 m the patches lie 0.5 m off the axis: range 1.118 m
  EXPECT_NEAR(ratios.front(), std::exp(-3.912 / visibility * std::sqrt(1.25)), 0.005);
}

TEST(CameraRender, UniformFogWithNoLightRendersBlackPlusNoise) {
  test::CameraRig rig(scenes::generateScene({"fog_rooms", 1, {}}));
  rig.lookAlongX({4.5, 4.0, 1.5});
  CameraSettings cs = allLightsOff(24);
  cs.fog.visibility_m = 3;
  sim::CameraImager cam(rig.model(), "cam0", cs, 4);
  const cv::Mat radiance = cam.renderRadiance(rig.data());
  EXPECT_EQ(cam.lastHorizonRadiance(), 0.0);
  EXPECT_EQ(cv::countNonZero(radiance > 0.0f), 0) << "the fog glows with no light";
  const cv::Mat img = cam.expose({radiance}, 0);
  cv::Scalar mean, std;
  cv::meanStdDev(img, mean, std);
  const double read_std = cs.exposure.noiseStdDn(0.0);
  EXPECT_NEAR(std[0], read_std, 0.25 * read_std);
  EXPECT_NEAR(mean[0], cs.exposure.black_level_dn, 0.3);
  EXPECT_EQ(fastCorners(img), 0);
}

TEST(CameraRender, FogAirlightFollowsTheLightReachingTheCamera) {
  // an open void: the fog seen along the axis (nothing hit) is Koschmieder's L_inf
  CameraSettings cs = darkNoiseless();
  cs.width = 120;
  cs.height = 90;
  cs.lighting.ambient = 0.2;
  cs.lighting.headlight = 0.4;
  cs.lighting.sky = 0.6;
  cs.fog.visibility_m = 5;
  const double open = 0.2 + 0.4 / 4 + 0.6 / 2, covered = 0.2 + 0.4 / 4;
  for (const bool roof : {false, true}) {
    test::CameraRig rig(voidScene(), roof ? "<geom name=\"roof\" type=\"box\" size=\"50 50 0.1\" "
                                            "pos=\"0 0 4\" material=\"dim\" user=\"1\"/>"
                                          : "");
    rig.lookAlongX({0, 0, 0});
    sim::CameraImager cam(rig.model(), "cam0", cs, 1);
    const cv::Mat r = cam.renderRadiance(rig.data());
    const double expected = roof ? covered : open;
    EXPECT_NEAR(cam.lastHorizonRadiance(), expected, 1e-9) << (roof ? "roof" : "open");
    EXPECT_NEAR(r.at<float>(45, 60), expected, 1e-6) << (roof ? "roof" : "open");
  }
  // the explicit airlight overrides it
  cs.fog.airlight = 0.75;
  test::CameraRig rig(voidScene());
  rig.lookAlongX({0, 0, 0});
  sim::CameraImager cam(rig.model(), "cam0", cs, 1);
  EXPECT_NEAR(cam.renderRadiance(rig.data()).at<float>(45, 60), 0.75, 1e-6);
}

TEST(CameraRender, OnboardLightGlowsInTheFogAlongItsCone) {
  test::CameraRig rig(voidScene());
  rig.lookAlongX({0, 0, 0});
  CameraSettings cs = darkNoiseless();
  cs.width = 360;
  cs.height = 270;
  cs.lighting.scene_lights = false;
  cs.lighting.onboard.enabled = true;
  cs.fog.visibility_m = 14;
  sim::CameraImager cam(rig.model(), "cam0", cs, 1);
  const cv::Mat r = cam.renderRadiance(rig.data());
  const sensors::FogScattering fog(cs.fog, cs.lighting.onboard, cam.intrinsics());
  EXPECT_NEAR(r.at<float>(135, 180), fog.glow(180, 135, INFINITY), 1e-6);
  EXPECT_GT(r.at<float>(135, 180), 0.1);                 // a visible glow on the axis
  EXPECT_LT(r.at<float>(135, 270), 0.5 * r.at<float>(135, 180));  // dimmer off it (27°)
  EXPECT_EQ(r.at<float>(0, 0), 0.0f);                    // dark outside the cone
}

}  // namespace
}  // namespace rvio
