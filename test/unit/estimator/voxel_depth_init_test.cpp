// RadVIO's voxel depth initialisation end to end through Odometry: a still rig
// facing a textured wall, radar scans of that wall, camera images. The features radvio creates
// start at the wall's distance from the radar voxel map; vio (no radar) starts them at the
// default inverse distance, far from it. Catches a hook that is not installed or not used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "rvio/estimator/odometry.h"
#include "support/synthetic_scene.h"

namespace rvio::estimator::radar {
namespace {

constexpr double kWallX = 6.0;  // the wall x = 6 m faces the rig (the default start, without radar, is 10 m)

OdometryConfig rigConfig(const std::string& name) {
  OdometryConfig c = OdometryConfig::preset(name);
  EstimatorConfig& e = c.estimator;
  e.camera.width = 320;
  e.camera.height = 240;
  e.camera.fx = e.camera.fy = 200.0;
  e.camera.cx = 159.5;
  e.camera.cy = 119.5;
  e.filter.camera = test::forwardCamera();
  e.filter.radar = SensorExtrinsics();  // radar x = body x, at the body origin
  e.vision.bucket_radius_px = 40.0;
  return c;
}

// Points of the wall seen by the radar (at rest: zero radial speed), on a grid of the voxel size
// shifted from scan to scan, so each 0.25 m voxel collects the 5 points a depth needs.
RadarScan wallScan(TimeNs t_ns, int k) {
  RadarScan scan;
  scan.t_ns = t_ns;
  scan.chirp_duration_ns = 18'400'000;
  const double dy = 0.05 * (k % 5), dz = 0.05 * ((k / 5) % 5);
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 32; ++j) {
      RadarPoint p;
      p.p_R = Vec3(kWallX, -5.0 + 0.25 * i + dy, -4.0 + 0.25 * j + dz);
      p.v_r = 0.0;
      p.snr_db = 20.0;
      scan.points.push_back(p);
    }
  }
  return scan;
}

// Relative errors of the distances at birth of the first features (first image with features).
std::vector<double> initialDistanceErrors(const std::string& name) {
  const OdometryConfig config = rigConfig(name);
  Odometry odo(config);
  test::PlaneScene scene;
  scene.wall_x = kWallX;
  scene.floor_z = -100.0;  // only the wall in view
  const SensorExtrinsics& cam = config.estimator.filter.camera;
  const cv::Mat view = scene.render(config.estimator.camera, cam.q_BS, cam.p_BS_B);
  int next_scan = 1;
  for (int k = 0; k <= 600; ++k) {  // 3 s at 200 Hz; radar at 10 Hz, images from 1 s at 20 Hz
    ImuSample s;
    s.t_ns = secondsToNs(0.005 * k);
    s.acc_B = Vec3(0, 0, kGravity);
    odo.addImu(s);
    // a scan is delivered once its frame has ended
    for (; next_scan * 100'000'000LL + 18'400'000 <= s.t_ns; ++next_scan) {
      odo.addRadar(wallScan(next_scan * 100'000'000LL, next_scan));
    }
    if (k >= 200 && k % 10 == 0) odo.addImage(Image{s.t_ns, view});
    for (const EstimatorOutput& o : odo.takeOutputs()) {
      if (o.source != EstimatorOutput::Source::kImage || o.features.empty()) continue;
      std::vector<double> errors;
      for (const FeatureOutput& f : o.features) {
        const Vec3 d_I = o.q_IB * (cam.q_BS * f.bearing_C);  // the rig is level, at the origin
        const double truth = (kWallX - cam.p_BS_B.x()) / d_I.x();
        errors.push_back(std::abs(f.distance_m - truth) / truth);
      }
      return errors;
    }
  }
  ADD_FAILURE() << name << ": no image output with features";
  return {};
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(VoxelDepthInit, RadvioStartsNewFeaturesAtTheRadarDistance) {
  const std::vector<double> radvio = initialDistanceErrors("radvio");
  const std::vector<double> vio = initialDistanceErrors("vio");
  ASSERT_GE(radvio.size(), 10u);
  ASSERT_GE(vio.size(), 10u);
  std::printf("median relative error of the initial feature distance: radvio %.3f, vio %.3f\n",
              median(radvio), median(vio));
  EXPECT_LT(median(radvio), 0.1);
  EXPECT_GT(median(vio), 0.4);  // the default start, 10 m, is far from the wall
}

}  // namespace
}  // namespace rvio::estimator::radar
