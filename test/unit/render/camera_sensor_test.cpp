// The camera on the lockstep clock: 20 Hz frames stamped at mid-exposure, rendered from the
// quadrotor's cam0 (the quadrotor itself invisible), the onboard light in the world model, and
// motion blur from sub-frames across the exposure.
#include "rvio/sim/render/camera_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rvio/scenes/scene.h"
#include "rvio/sim/world/mujoco_runtime.h"
#include "rvio/sim/world/simulation.h"
#include "rvio/sim/world/world.h"

namespace rvio::sim {
namespace {

scenes::SceneXml smallForest() {
  return scenes::generateScene({"forest", 4, {{"size_m", 40}, {"trees", 60}, {"clutter", 30},
                                              {"lane_a_m", 12}, {"lane_b_m", 8}}});
}

std::vector<Image> fly(const std::vector<Eigen::Vector3d>& waypoints, double speed, double seconds,
                       const sensors::CameraSettings& cs,
                       const scenes::SceneXml& scene = smallForest()) {
  auto world = std::make_shared<const WorldModel>(scene, QuadrotorParams{}, SensorMounts{});
  WaypointTrajectoryOptions opt;
  opt.max_speed_mps = speed;
  opt.hold_s = 0.2;
  auto traj = std::make_shared<const WaypointTrajectory>(waypoints, opt);
  Simulation sim(world, traj);
  std::vector<Image> images;
  sim.add(std::make_unique<CameraSensor>(cs, 9, [&](const Image& im) { images.push_back(im); }));
  sim.runUntil(static_cast<TimeNs>(seconds * kNsPerSecond));
  return images;
}

sensors::CameraSettings small() {
  sensors::CameraSettings cs;
  cs.width = 240;
  cs.height = 180;
  return cs;
}

TEST(CameraSensor, TwentyHertzFramesStampedAtMidExposure) {
  installMujocoHandlers();
  const auto images = fly({{12, 0, 1.5}}, 2.0, 0.5, small());
  ASSERT_EQ(images.size(), 10u);  // 50, 100, ..., 500 ms
  for (size_t k = 0; k < images.size(); ++k) {
    EXPECT_EQ(images[k].t_ns, static_cast<TimeNs>(k + 1) * 50'000'000);
    EXPECT_EQ(images[k].gray.type(), CV_8UC1);
    EXPECT_EQ(images[k].gray.cols, 240);
    EXPECT_EQ(images[k].gray.rows, 180);
  }
  // a forest in daylight, not the inside of the quadrotor
  cv::Scalar mean, std;
  cv::meanStdDev(images.back().gray, mean, std);
  EXPECT_GT(mean[0], 40);
  EXPECT_GT(std[0], 15);
}

TEST(CameraSensor, SubframeTimesSpanTheExposure) {
  sensors::CameraSettings cs = small();
  cs.exposure.exposure_ms = 10;
  cs.blur_subframes = 4;
  const CameraSensor cam(cs, 1, nullptr);
  EXPECT_EQ(cam.subframeTimeNs(0, 0), 50'000'000 - 3'750'000);
  EXPECT_EQ(cam.subframeTimeNs(0, 3), 50'000'000 + 3'750'000);
  EXPECT_EQ(cam.subframeTimeNs(2, 1), 150'000'000 - 1'250'000);
}

TEST(CameraSensor, MotionBlurSmoothsTheImageOfAFastFlight) {
  installMujocoHandlers();
  const std::vector<Eigen::Vector3d> path = {{12, 0, 1.5}, {12, 8, 1.5}};
  sensors::CameraSettings sharp = small();
  sharp.exposure.exposure_ms = 20;
  sharp.exposure.noise = false;
  sensors::CameraSettings blurred = sharp;
  blurred.blur_subframes = 8;
  const auto a = fly(path, 6.0, 1.6, sharp), b = fly(path, 6.0, 1.6, blurred);
  // the blurred frame at 1.6 s needs sub-frames after 1.6 s: one frame fewer
  ASSERT_EQ(a.size(), b.size() + 1);
  ASSERT_EQ(a[b.size() - 1].t_ns, b.back().t_ns);
  const auto sharpness = [](const cv::Mat& g) {
    cv::Mat lap;
    cv::Laplacian(g, lap, CV_32F);
    return cv::mean(cv::abs(lap))[0];
  };
  EXPECT_LT(sharpness(b.back().gray), 0.9 * sharpness(a[b.size() - 1].gray));
  // hovering at the start both are the same image (up to rounding of the average)
  EXPECT_LT(cv::norm(a.front().gray, b.front().gray, cv::NORM_INF), 2.0);
}

TEST(CameraSensor, WorldHasTheOnboardLightAndItWorks) {
  installMujocoHandlers();
  sensors::CameraSettings dark = small();
  dark.lighting.ambient = dark.lighting.headlight = dark.lighting.sky = 0;
  dark.lighting.scene_lights = false;
  dark.exposure.noise = false;
  dark.exposure.exposure_ms = 20;
  dark.exposure.gain_db = 12;
  sensors::CameraSettings lit = dark;
  lit.lighting.onboard.enabled = true;
  // a wall 3 m ahead of the start
  scenes::SceneXml scene = scenes::generateScene({"flat", 0, {}});
  scene.worldbody += "<geom name=\"wall\" type=\"box\" size=\"0.1 5 3\" pos=\"3.1 0 2\" user=\"1\"/>";
  const auto off = fly({{0, 0, 1.5}}, 2.0, 0.1, dark, scene);
  const auto on = fly({{0, 0, 1.5}}, 2.0, 0.1, lit, scene);
  EXPECT_LE(cv::mean(off.back().gray)[0], dark.exposure.black_level_dn + 0.5);
  EXPECT_GT(cv::mean(on.back().gray)[0], cv::mean(off.back().gray)[0] + 5.0);
}

TEST(CameraSensor, AutoExposureBrightensTheDarkAndTheBlurWindowFollows) {
  installMujocoHandlers();
  sensors::CameraSettings cs = small();
  cs.lighting.ambient = cs.lighting.headlight = cs.lighting.sky = 0;
  cs.lighting.scene_lights = false;
  cs.lighting.onboard.enabled = true;
  cs.blur_subframes = 2;
  sensors::AutoExposureSettings& a = cs.exposure.auto_exposure;
  a.enabled = true;
  a.max_exposure_ms = 20;
  a.max_gain_db = 24;
  scenes::SceneXml scene = scenes::generateScene({"flat", 0, {}});
  scene.worldbody += "<geom name=\"wall\" type=\"box\" size=\"0.1 5 3\" pos=\"2.1 0 2\" user=\"1\"/>";
  auto world = std::make_shared<const WorldModel>(scene, QuadrotorParams{}, SensorMounts{});
  auto traj = std::make_shared<const WaypointTrajectory>(std::vector<Eigen::Vector3d>{{0, 0, 1.5}},
                                                         WaypointTrajectoryOptions{});
  Simulation sim(world, traj);
  std::vector<Image> images;
  auto sensor = std::make_unique<CameraSensor>(cs, 9, [&](const Image& im) { images.push_back(im); });
  const CameraSensor* cam = sensor.get();
  sim.add(std::move(sensor));
  sim.runUntil(1'000'000'000);
  ASSERT_GE(images.size(), 19u);
  EXPECT_EQ(images.front().exposure_ms, 5.0);  // the configured start
  EXPECT_EQ(images.front().gain_db, 0.0);
  const Image& last = images.back();
  EXPECT_GT(last.exposure_ms * std::pow(10.0, last.gain_db / 20), 5.0) << "did not brighten";
  EXPECT_LE(last.exposure_ms, a.max_exposure_ms);
  EXPECT_LE(last.gain_db, a.max_gain_db);
  EXPECT_NEAR(sensors::AutoExposure::level(last.gray, cs.exposure.black_level_dn), a.target,
              0.1 * a.target)
      << last.exposure_ms << " ms " << last.gain_db << " dB";
  // the sub-frames of the next frame span its exposure
  const uint64_t k = cam->framesEmitted();
  EXPECT_NEAR(static_cast<double>(cam->subframeTimeNs(k, 1) - cam->subframeTimeNs(k, 0)),
              cam->exposure().exposure_ms * 1e6 / 2, 1.0);
}

}  // namespace
}  // namespace rvio::sim
