// Tests for estimator/src/update/image_update.cpp, the photometric image update: its Jacobian
// w.r.t. the feature bearing against central differences, and a rendered scene with known motion
// tracked with bounded error by the estimator.
#include "rvio/estimator/update/image_update.h"

#include <gtest/gtest.h>

#include <random>

#include "rvio/estimator/odometry.h"
#include "support/jacobian_check.h"
#include "support/synthetic_scene.h"

using namespace rvio::estimator;

namespace {

rvio::PinholeIntrinsics smallCamera() {
  rvio::PinholeIntrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = k.fy = 200.0;
  k.cx = 159.5;
  k.cy = 119.5;
  return k;
}

}  // namespace

TEST(ImageUpdate, PhotometricJacobianMatchesNumericDerivativeOfInnovation) {
  const rvio::PinholeIntrinsics k = smallCamera();
  const PinholeCamera cam(k);
  // A smooth texture: the residual's Jacobian uses reference-patch gradients from central
  // differences, which match the true derivative only for structure larger than a few pixels.
  rvio::test::PlaneScene scene;
  scene.coarse_cell = 0.6;
  scene.fine_weight = 0.0;
  const cv::Mat img = scene.render(k, rvio::test::forwardCamera().q_BS, Vec3::Zero());
  vision::ImagePyramid pyr;
  pyr.build(img, 4);
  VisionConfig cfg;
  const vision::PhotometricOptions popt = photometricOptions(cfg);
  const Eigen::Matrix2d kI = Eigen::Matrix2d::Identity();
  int checked = 0;
  for (const Vec2& c0 : {Vec2(100.0, 80.0), Vec2(200.0, 150.0), Vec2(150.0, 60.0)}) {
    const vision::MultilevelPatch patch = vision::MultilevelPatch::extract(pyr, c0, 2);
    ASSERT_TRUE(patch.isValidRange(0, 2));
    const vision::PhotometricReference reference(patch, kI, popt.min_level, popt.max_level);
    FilterState x(StateLayout(2, false));
    x.features[1].active = true;
    x.features[1].bearing = Bearing::fromVector(cam.unproject(c0 + Vec2(0.4, -0.3)));
    VecX r;
    MatX H;
    ASSERT_TRUE(photometricMeasurement(x, 1, reference, pyr, cam, popt, 8.0, r, H));
    const int b = x.layout.bearing(1);
    // Only the two bearing entries of the feature's own slot are non-zero.
    EXPECT_EQ((H.leftCols(b).cwiseAbs().sum() + H.rightCols(H.cols() - b - 2).cwiseAbs().sum()),
              0.0);
    // the residual with the feature's bearing set to mu
    auto residual = [&](const Bearing& mu) -> VecX {
      FilterState y = x;
      y.features[1].bearing = mu;
      VecX ry;
      MatX hy;
      EXPECT_TRUE(photometricMeasurement(y, 1, reference, pyr, cam, popt, 8.0, ry, hy));
      return ry;
    };
    const Eigen::Matrix2d h = H.block<2, 2>(0, b);
    // H uses the reference gradients (ROVIO's approximation): every entry within 10 % of its norm
    // (at most 4.5 % here). Step of ~0.05 px: the residual is smooth at that scale (cubic
    // sampling).
    EXPECT_MANIFOLD_JACOBIAN_NEAR(
        "H of the bearing, feature at " + rvio::test::str(c0),
        h,
        residual,
        x.features[1].bearing,
        [](const Bearing& mu, const VecX& d) { return mu.boxPlus(d); },
        0.1 * h.norm(),
        2.5e-4);
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

namespace {

struct SceneRun {
  double final_position_error = 0.0;
  double max_velocity_error = 0.0;
  double final_velocity_error = 0.0;
  double path_length = 0.0;
  double mean_tracked = 0.0;
  double max_heading_error_deg = 0.0;  ///< rotation error about the world vertical
  bool diverged = false;
};

struct ImuErrors {
  Vec3 acc_bias = Vec3::Zero();
  Vec3 gyr_bias = Vec3::Zero();
  double acc_sigma = 0.0;  ///< per sample, m/s²
  double gyr_sigma = 0.0;  ///< per sample, rad/s
};

SceneRun runScene(double seconds, const ImuErrors& imu_err = {}, double init_yaw_var = 0.0) {
  std::mt19937 rng(77);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const rvio::PinholeIntrinsics k = smallCamera();
  const rvio::test::PlaneScene scene;
  const rvio::test::WobbleTrajectory traj;
  EstimatorConfig cfg;
  cfg.camera = k;
  cfg.filter.camera = rvio::test::forwardCamera();
  cfg.vision.bucket_radius_px = 40.0;  // the small image holds 25 features 40 px apart
  cfg.filter.init.yaw = init_yaw_var;
  Odometry est(OdometryConfig::preset("vio", cfg));
  SceneRun run;
  const rvio::TimeNs imu_dt = rvio::secondsToNs(1.0 / 200.0);
  const rvio::TimeNs img_dt = rvio::secondsToNs(1.0 / 20.0);
  const rvio::TimeNs end = rvio::secondsToNs(seconds);
  Vec3 prev = traj.at(0).p_IB_I;
  int images = 0, tracked = 0;
  for (rvio::TimeNs t = 0; t <= end; t += imu_dt) {
    rvio::ImuSample m = traj.imu(t);
    m.acc_B += imu_err.acc_bias + imu_err.acc_sigma * Vec3(gauss(rng), gauss(rng), gauss(rng));
    m.gyr_B += imu_err.gyr_bias + imu_err.gyr_sigma * Vec3(gauss(rng), gauss(rng), gauss(rng));
    est.addImu(m);
    if (t % img_dt == 0 && t > 0) {
      const rvio::test::TrajectoryPoint s = traj.at(rvio::nsToSeconds(t));
      const rvio::SensorExtrinsics& cam = cfg.filter.camera;
      const cv::Mat img = scene.render(k, s.q_IB * cam.q_BS, s.p_IB_I + s.q_IB * cam.p_BS_B);
      est.addImage(rvio::Image{t, img});
    }
    for (const EstimatorOutput& o : est.takeOutputs()) {
      const rvio::test::TrajectoryPoint s = traj.at(rvio::nsToSeconds(o.t_ns));
      const double ve = (o.v_B - s.q_IB.conjugate() * s.v_I).norm();
      run.max_velocity_error = std::max(run.max_velocity_error, o.t_ns > rvio::secondsToNs(2.0) ? ve : 0.0);
      run.final_velocity_error = ve;
      run.final_position_error = (o.p_IB_I - s.p_IB_I).norm();
      const Vec3 err_I = s.q_IB * logQuat(s.q_IB.conjugate() * o.q_IB);
      run.max_heading_error_deg = std::max(run.max_heading_error_deg, std::abs(err_I.z()) * 180 / M_PI);
      if (o.source == EstimatorOutput::Source::kImage) {
        ++images;
        tracked += o.health.features_tracked;
      }
    }
    const Vec3 p = traj.at(rvio::nsToSeconds(t)).p_IB_I;
    run.path_length += (p - prev).norm();
    prev = p;
  }
  run.mean_tracked = images ? static_cast<double>(tracked) / images : 0.0;
  run.diverged = est.health().diverged;
  return run;
}

}  // namespace

TEST(ImageUpdate, RenderedSceneWithKnownMotionIsTrackedWithBoundedError) {
  const SceneRun run = runScene(6.0);
  EXPECT_FALSE(run.diverged);
  EXPECT_GT(run.mean_tracked, 10.0);
  EXPECT_GT(run.path_length, 2.0);
  // Without vision the 6 s IMU-only drift from the initial σ_v = 1 m/s prior is metres; with it
  // the error stays a few percent of the path.
  EXPECT_LT(run.final_position_error, 0.1 * run.path_length) << "path " << run.path_length;
  EXPECT_LT(run.max_velocity_error, 0.25);
  EXPECT_LT(run.final_velocity_error, 0.1);
  std::printf("scene: path %.2f m, final position error %.3f m, final velocity error %.3f m/s, "
              "max velocity error after 2 s %.3f m/s, mean tracked %.1f\n",
              run.path_length, run.final_position_error, run.final_velocity_error,
              run.max_velocity_error, run.mean_tracked);
}

TEST(ImageUpdate, RenderedSceneWithNoisyBiasedImuStaysBounded) {
  ImuErrors e;
  e.acc_bias = Vec3(0.05, -0.03, 0.04);
  e.gyr_bias = Vec3(0.003, -0.002, 0.004);
  e.acc_sigma = 0.02;   // ≈ 1.4e-3 m/s/√Hz at 200 Hz
  e.gyr_sigma = 0.002;  // ≈ 1.4e-4 rad/s/√Hz
  const SceneRun run = runScene(6.0, e);
  EXPECT_FALSE(run.diverged);
  EXPECT_LT(run.final_position_error, 0.1 * run.path_length);
  EXPECT_LT(run.final_velocity_error, 0.15);
  std::printf("noisy scene: path %.2f m, final position error %.3f m, final velocity error %.3f "
              "m/s, mean tracked %.1f\n",
              run.path_length, run.final_position_error, run.final_velocity_error,
              run.mean_tracked);
}

// The heading is unobservable: the first IMU sample defines it (init.yaw = 0), and vision must not
// move it. With ROVIO's isotropic 0.1 rad² attitude prior, every tilt correction leaked heading
// variance into tilt (body-side error, reset Jacobian) and the image updates then turned the
// heading: forest1 jumped 27° in 0.5 s. The same prior on this scene must not be the default.
TEST(ImageUpdate, VisionDoesNotTurnTheUnobservableHeading) {
  ImuErrors e;
  e.acc_bias = Vec3(0.05, -0.03, 0.04);
  e.gyr_bias = Vec3(0.0003, -0.0002, 0.0004);
  e.acc_sigma = 0.02;
  e.gyr_sigma = 0.002;
  const SceneRun gauge = runScene(6.0, e, 0.0);
  const SceneRun isotropic = runScene(6.0, e, 0.1);
  std::printf("heading error: gauge-fixed %.3f deg, isotropic prior %.3f deg\n",
              gauge.max_heading_error_deg, isotropic.max_heading_error_deg);
  EXPECT_LT(gauge.max_heading_error_deg, 0.5);
  EXPECT_GT(isotropic.max_heading_error_deg, 1.0);  // the failure mode is real on this scene
  EXPECT_EQ(EstimatorConfig().filter.init.yaw, 0.0);
}
