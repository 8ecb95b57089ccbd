// Odometry: time ordering, rejected inputs counted, divergence flag, determinism of two
// side-by-side odometries, a stationary rig staying still, configuration from YAML.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <initializer_list>
#include <map>
#include <opencv2/core.hpp>

#include "rvio/estimator/odometry.h"
#include "rvio/estimator/vision/image_pyramid.h"
#include "support/synthetic_scene.h"

using namespace rvio::estimator;
using rvio::secondsToNs;

namespace {

EstimatorConfig smallConfig() {
  EstimatorConfig cfg;
  cfg.camera.width = 320;
  cfg.camera.height = 240;
  cfg.camera.fx = cfg.camera.fy = 200.0;
  cfg.camera.cx = 159.5;
  cfg.camera.cy = 119.5;
  cfg.filter.camera = rvio::test::forwardCamera();
  cfg.vision.bucket_radius_px = 40.0;  // the small image holds 25 features 40 px apart
  return cfg;
}

rvio::ImuSample still(rvio::TimeNs t) {
  rvio::ImuSample s;
  s.t_ns = t;
  s.acc_B = Vec3(0, 0, rvio::kGravity);
  return s;
}

cv::Mat stillView(const EstimatorConfig& cfg) {
  return rvio::test::PlaneScene().render(cfg.camera, cfg.filter.camera.q_BS,
                                         cfg.filter.camera.p_BS_B);
}

/// 1.5 s of the wobble over the plane (IMU at 200 Hz, images at 20 Hz from the camera of `cfg`),
/// every message to each estimator in turn, all of them given the same image. Returns the images.
int flyWobble(const EstimatorConfig& cfg, std::initializer_list<Odometry*> estimators) {
  const rvio::test::WobbleTrajectory traj;
  const rvio::test::PlaneScene scene;
  int images = 0;
  for (int k = 0; k <= 300; ++k) {
    const rvio::TimeNs t = secondsToNs(0.005 * k);
    for (Odometry* e : estimators) e->addImu(traj.imu(t));
    if (k % 10 == 0 && k > 0) {
      const rvio::test::TrajectoryPoint s = traj.at(rvio::nsToSeconds(t));
      const rvio::SensorExtrinsics& cam = cfg.filter.camera;
      const cv::Mat img =
          scene.render(cfg.camera, s.q_IB * cam.q_BS, s.p_IB_I + s.q_IB * cam.p_BS_B);
      for (Odometry* e : estimators) e->addImage(rvio::Image{t, img});
      ++images;
    }
  }
  return images;
}

}  // namespace

TEST(Odometry, RejectsAndCountsBadImuSamples) {
  Odometry est(OdometryConfig::preset("vio", smallConfig()));
  EXPECT_TRUE(est.addImu(still(secondsToNs(1.0))));
  EXPECT_FALSE(est.addImu(still(secondsToNs(1.0))));  // duplicate
  EXPECT_FALSE(est.addImu(still(secondsToNs(0.5))));  // out of order
  rvio::ImuSample bad = still(secondsToNs(1.1));
  bad.acc_B.x() = std::nan("");
  EXPECT_FALSE(est.addImu(bad));
  bad.acc_B.x() = 0.0;
  bad.gyr_B.z() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(est.addImu(bad));
  EXPECT_TRUE(est.addImu(still(secondsToNs(1.2))));
  const Health& h = est.health();
  EXPECT_EQ(h.imu_duplicate, 1);
  EXPECT_EQ(h.imu_out_of_order, 1);
  EXPECT_EQ(h.imu_nonfinite, 2);
  EXPECT_EQ(h.imu_samples, 2);
}

TEST(Odometry, RejectsAndCountsBadImages) {
  EstimatorConfig cfg = smallConfig();
  cfg.max_measurement_latency_s = 0.1;
  Odometry est(OdometryConfig::preset("vio", cfg));
  // Before the first IMU sample: nothing to anchor it.
  EXPECT_FALSE(est.addImage(rvio::Image{secondsToNs(0.01), stillView(cfg)}));
  // IMU to 0.5 s: the IMU-only propagation lags 0.1 s here, so the state is at 0.4 s.
  for (int k = 0; k <= 100; ++k) est.addImu(still(secondsToNs(0.005 * k)));
  EXPECT_FALSE(est.addImage(rvio::Image{secondsToNs(0.45), cv::Mat()}));
  EXPECT_FALSE(est.addImage(rvio::Image{secondsToNs(0.45), cv::Mat(240, 320, CV_32F, 0.5)}));
  EXPECT_FALSE(est.addImage(rvio::Image{secondsToNs(0.45), cv::Mat(100, 100, CV_8UC1, 7)}));
  EXPECT_FALSE(
      est.addImage(rvio::Image{secondsToNs(0.45), cv::Mat(240, 320, CV_8UC1, cv::Scalar(0))}));
  EXPECT_TRUE(est.addImage(rvio::Image{secondsToNs(0.48), stillView(cfg)}));
  EXPECT_FALSE(est.addImage(rvio::Image{secondsToNs(0.48), stillView(cfg)}));  // duplicate stamp
  EXPECT_FALSE(est.addImage(rvio::Image{secondsToNs(0.46), stillView(cfg)}));  // older
  EXPECT_FALSE(est.addImage(rvio::Image{secondsToNs(0.3), stillView(cfg)}));   // behind the state
  const Health& h = est.health();
  EXPECT_EQ(h.before_init, 1);
  EXPECT_EQ(h.images_empty, 2);
  EXPECT_EQ(h.images_wrong_size, 1);
  EXPECT_EQ(h.images_black, 1);
  EXPECT_EQ(h.images_late, 3);
  EXPECT_EQ(h.images_processed, 1);
  EXPECT_GT(h.features_active, 5);
}

TEST(Odometry, VioIgnoresRadarScansAndEveryConfigurationRejectsBadOnes) {
  EstimatorConfig cfg = smallConfig();
  cfg.max_measurement_latency_s = 0.1;
  Odometry est(OdometryConfig::preset("vio", cfg));
  for (int k = 0; k <= 100; ++k) est.addImu(still(secondsToNs(0.005 * k)));
  rvio::RadarScan scan;
  scan.t_ns = secondsToNs(0.45);
  scan.points.push_back({Vec3(3, 0, 0), -0.1, 10.0});
  EXPECT_TRUE(est.addRadar(scan));
  scan.t_ns = secondsToNs(0.47);
  scan.points[0].v_r = std::nan("");
  EXPECT_FALSE(est.addRadar(scan));
  scan.points[0].v_r = 0.0;
  scan.t_ns = secondsToNs(0.2);
  EXPECT_FALSE(est.addRadar(scan));  // behind the state
  est.addImu(still(secondsToNs(0.5)));
  est.addImu(still(secondsToNs(0.55)));
  EXPECT_EQ(est.health().radar_ignored, 1);
  EXPECT_EQ(est.health().radar_invalid, 1);
  EXPECT_EQ(est.health().radar_late, 1);
  EXPECT_EQ(est.health().radar_processed, 0);
}

TEST(Odometry, TheRadarUpdateSeesTheStateAtTheMidChirpTime) {
  EstimatorConfig cfg = smallConfig();
  cfg.max_measurement_latency_s = 0.1;
  Odometry est(OdometryConfig::preset("rio", cfg));
  for (int k = 0; k <= 120; ++k) est.addImu(still(secondsToNs(0.005 * k)));
  rvio::TimeNs seen = 0;
  int scans = 0;
  est.setRadarScanObserver([&](const rvio::RadarScan&, const radar::RadarScanReport& report) {
    seen = est.filter().state().t_ns;
    scans += report.processed ? 1 : 0;
  });
  rvio::RadarScan scan;
  scan.t_ns = secondsToNs(0.55);
  scan.chirp_duration_ns = secondsToNs(0.02);
  for (int i = 0; i < 8; ++i) {  // a still rig: zero radial speed on every bearing
    scan.points.push_back({Vec3(3.0, -1.5 + 0.4 * i, 0.3 * (i % 3) - 0.3), 0.0, 20.0});
  }
  EXPECT_TRUE(est.addRadar(scan));
  est.addImu(still(secondsToNs(0.65)));
  EXPECT_EQ(seen, secondsToNs(0.56));
  EXPECT_EQ(scans, 1);
  EXPECT_EQ(est.health().radar_ignored, 0);
  EXPECT_EQ(est.health().radar_processed, 1);
}

TEST(Odometry, IndefiniteCovarianceWithPositiveDiagonalIsRepaired) {
  EstimatorConfig cfg = smallConfig();
  cfg.max_measurement_latency_s = 0.1;
  Odometry est(OdometryConfig::preset("vio", cfg));
  for (int k = 0; k <= 100; ++k) est.addImu(still(secondsToNs(0.005 * k)));
  // Leave the x and y velocity "correlated" at 1.5: the diagonal stays positive, the 2x2 block's
  // eigenvalues are σ²(1 ± 1.5), one of them negative; the next IMU-only step's guard repairs it.
  MatX& P = est.filter().state().P;
  const int v = StateLayout::kVel;
  const double cross = 1.5 * std::sqrt(P(v, v) * P(v + 1, v + 1));
  P(v, v + 1) = P(v + 1, v) = cross;
  est.addImu(still(secondsToNs(0.6)));
  EXPECT_EQ(est.health().non_pd_repairs, 1);
  EXPECT_FALSE(est.health().diverged);
  ASSERT_TRUE(est.latest());
  const Eigen::SelfAdjointEigenSolver<MatX> es(est.latest()->covariance);
  EXPECT_GE(es.eigenvalues().minCoeff(), -1e-12 * est.latest()->covariance.diagonal().maxCoeff());
}

TEST(Odometry, DivergenceSetsTheFlagAndOutputsStayFinite) {
  Odometry est(OdometryConfig::preset("vio", smallConfig()));
  for (int k = 0; k <= 2000; ++k) {
    rvio::ImuSample s = still(secondsToNs(0.005 * k));
    if (k > 100) s.acc_B.x() = 500.0;  // 50 g: the speed limit is passed within a second
    est.addImu(s);
  }
  EXPECT_TRUE(est.health().diverged);
  EXPECT_FALSE(est.health().diverged_reason.empty());
  ASSERT_TRUE(est.latest());
  EXPECT_TRUE(est.latest()->p_IB_I.allFinite());
  EXPECT_TRUE(est.latest()->covariance.allFinite());
  EXPECT_TRUE(est.latest()->health.diverged);
  for (const EstimatorOutput& o : est.takeOutputs()) EXPECT_TRUE(o.v_B.allFinite());
}

TEST(Odometry, StationaryRigWithImagesStaysStill) {
  const EstimatorConfig cfg = smallConfig();
  Odometry est(OdometryConfig::preset("vio", cfg));
  const cv::Mat view = stillView(cfg);
  for (int k = 0; k <= 1000; ++k) {  // 5 s at 200 Hz, images at 20 Hz
    const rvio::TimeNs t = secondsToNs(0.005 * k);
    est.addImu(still(t));
    if (k % 10 == 0 && k > 0) est.addImage(rvio::Image{t, view});
  }
  ASSERT_TRUE(est.latest());
  const EstimatorOutput& o = *est.latest();
  EXPECT_LT(o.p_IB_I.norm(), 0.01);
  EXPECT_LT(o.v_B.norm(), 0.01);
  EXPECT_GT(o.health.features_tracked, 10);
  EXPECT_FALSE(o.health.diverged);
}

TEST(Odometry, TwoEstimatorsSideBySideAreIndependentAndDeterministic) {
  EstimatorConfig cfg = smallConfig();
  Odometry a(OdometryConfig::preset("vio", cfg)), b(OdometryConfig::preset("vio", cfg));
  cfg.filter.max_features = 5;
  Odometry c(OdometryConfig::preset("vio", cfg));
  flyWobble(cfg, {&a, &b, &c});
  ASSERT_TRUE(a.latest() && b.latest() && c.latest());
  EXPECT_EQ(a.latest()->p_IB_I, b.latest()->p_IB_I);
  EXPECT_EQ(a.latest()->covariance, b.latest()->covariance);
  EXPECT_LE(c.latest()->features.size(), 5u);
  EXPECT_GT(a.latest()->features.size(), 5u);
}

TEST(EstimatorConfig, DefaultsAreTheDocumentedValues) {
  const EstimatorConfig c;
  EXPECT_EQ(c.filter.max_features, 25);
  EXPECT_FALSE(c.filter.estimate_camera_extrinsics);
  EXPECT_EQ(c.vision.pyramid_levels, 4);
  EXPECT_EQ(c.vision.patch_size, 6);
  EXPECT_EQ(c.vision.min_level, 1);
  EXPECT_EQ(c.vision.max_level, 2);
  EXPECT_DOUBLE_EQ(c.vision.intensity_noise, 400.0);
  EXPECT_DOUBLE_EQ(c.vision.chi2_threshold, 9.21);
  EXPECT_DOUBLE_EQ(c.vision.iekf_stop_norm, 1e-4);
  EXPECT_EQ(c.vision.iekf_max_iterations, 20);
  EXPECT_DOUBLE_EQ(c.vision.init_distance_m, 10.0);
  EXPECT_DOUBLE_EQ(c.vision.init_inv_distance_var_factor, 4.0);
  EXPECT_NO_THROW(c.validate());
}

TEST(EstimatorConfig, ReadsYamlAndReportsEveryProblem) {
  const EstimatorConfig c = parseEstimatorConfig(
      "max_features: 10\ncamera: {width: 640, height: 480, fx: 300, fy: 300, cx: 319.5, cy: 239.5,"
      " q_BC_xyzw: [0, 0, 0, 1], p_BC_B: [0.1, 0, 0]}\nprocess_noise: {preset: rovio, pos: 2e-4}\n"
      "vision: {intensity_noise: 100, max_level: 3}\n",
      "good.yaml");
  EXPECT_EQ(c.filter.max_features, 10);
  EXPECT_EQ(c.camera.width, 640);
  EXPECT_DOUBLE_EQ(c.filter.camera.p_BS_B.x(), 0.1);
  EXPECT_DOUBLE_EQ(c.filter.noise.pos, 2e-4);
  EXPECT_DOUBLE_EQ(c.filter.noise.att, ProcessNoise::rovio().att);
  EXPECT_DOUBLE_EQ(c.vision.intensity_noise, 100.0);
  EXPECT_EQ(c.vision.max_level, 3);
  try {
    parseEstimatorConfig(
        "max_features: -1\ncamera: {q_BC_xyzw: [0, 0, 0, 2]}\nvision: {min_level: 3, max_level: 2,"
        " typo: 1}\nprocess_noise: {preset: fast}\n",
        "bad.yaml");
    FAIL() << "accepted a bad configuration";
  } catch (const rvio::config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:1:"), std::string::npos) << what;
    EXPECT_NE(what.find("max_features"), std::string::npos) << what;
    EXPECT_NE(what.find("camera.q_BC_xyzw"), std::string::npos) << what;
    EXPECT_NE(what.find("vision.typo"), std::string::npos) << what;
    EXPECT_NE(what.find("vision.min_level"), std::string::npos) << what;
    EXPECT_NE(what.find("process_noise.preset"), std::string::npos) << what;
  }
}

TEST(EstimatorConfig, InvalidStructIsRejectedByTheConstructor) {
  EstimatorConfig c;
  c.vision.max_level = 7;
  EXPECT_THROW(Odometry{OdometryConfig::preset("vio", c)}, std::invalid_argument);
}

TEST(Odometry, ImagesBehindTheImuWithinTheLatencyAreProcessedInOrder) {
  const EstimatorConfig cfg = smallConfig();  // max_measurement_latency_s = 0.5
  Odometry est(OdometryConfig::preset("vio", cfg));
  for (int k = 0; k <= 200; ++k) est.addImu(still(secondsToNs(0.005 * k)));  // to 1.0 s
  EXPECT_TRUE(est.addImage(rvio::Image{secondsToNs(0.7), stillView(cfg)}));
  EXPECT_TRUE(est.addImage(rvio::Image{secondsToNs(0.75), stillView(cfg)}));
  EXPECT_EQ(est.health().images_processed, 2);
  EXPECT_EQ(est.health().images_late, 0);
  std::vector<EstimatorOutput> out = est.takeOutputs();
  ASSERT_FALSE(out.empty());
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_LT(out[i - 1].t_ns, out[i].t_ns);
  EXPECT_EQ(out.back().t_ns, secondsToNs(0.75));
  EXPECT_EQ(out.back().source, EstimatorOutput::Source::kImage);
}

TEST(Odometry, AnImageIsBlackOnlyIfAllItsPixelsAreWithinOne) {
  // The contrast check stops at the first row that shows max − min ≥ 2; it must still see a
  // difference in the very last pixel and still call a ±1 image black.
  EstimatorConfig cfg = smallConfig();
  cfg.vision.enabled = false;
  Odometry est(OdometryConfig::preset("vio", cfg));
  for (int k = 0; k <= 200; ++k) est.addImu(still(secondsToNs(0.005 * k)));
  cv::Mat flat(240, 320, CV_8UC1, cv::Scalar(100));
  flat.at<uchar>(0, 0) = 101;
  flat.at<uchar>(239, 319) = 99;  // range 2, but only with the last pixel
  EXPECT_TRUE(est.addImage(rvio::Image{secondsToNs(0.8), flat.clone()}));
  flat.at<uchar>(239, 319) = 100;  // range 1
  EXPECT_FALSE(est.addImage(rvio::Image{secondsToNs(0.85), flat.clone()}));
  EXPECT_EQ(est.health().images_black, 1);
  EXPECT_EQ(est.health().images_processed, 1);
}

TEST(Odometry, AnImageWaitingForTheImuIsCopiedSoTheCallerMayReuseItsBuffer) {
  // An image ahead of the IMU waits in the estimator; the caller then overwrites its buffer.
  // The estimates must be those of a caller that left the buffer alone.
  const EstimatorConfig cfg = smallConfig();
  const OdometryConfig vio = OdometryConfig::preset("vio", cfg);
  Odometry kept(vio), reused(vio);
  for (Odometry* e : {&kept, &reused}) {
    for (int k = 0; k <= 100; ++k) e->addImu(still(secondsToNs(0.005 * k)));  // to 0.5 s
  }
  const cv::Mat view = stillView(cfg);
  cv::Mat buffer = view.clone();
  EXPECT_TRUE(kept.addImage(rvio::Image{secondsToNs(0.52), view.clone()}));
  EXPECT_TRUE(reused.addImage(rvio::Image{secondsToNs(0.52), buffer}));
  EXPECT_EQ(reused.health().images_processed, 0);  // still waiting
  buffer.setTo(cv::Scalar(0));
  for (Odometry* e : {&kept, &reused}) {
    for (int k = 101; k <= 120; ++k) e->addImu(still(secondsToNs(0.005 * k)));
  }
  EXPECT_EQ(reused.health().images_processed, 1);
  EXPECT_EQ(reused.health().features_active, kept.health().features_active);
  EXPECT_GT(reused.health().features_active, 5);
  ASSERT_TRUE(reused.latest() && kept.latest());
  EXPECT_EQ(reused.latest()->p_IB_I, kept.latest()->p_IB_I);
  EXPECT_EQ(reused.latest()->covariance, kept.latest()->covariance);
}

TEST(Odometry, EstimatorsSharingOnePyramidPerImageGiveTheEstimatesOfOneBuildingItsOwn) {
  const EstimatorConfig cfg = smallConfig();
  const OdometryConfig vio = OdometryConfig::preset("vio", cfg);
  Odometry own(vio), b(vio), c(vio);
  // the source: one pyramid per stamp, built by whichever estimator asks first
  std::map<rvio::TimeNs, std::shared_ptr<vision::ImagePyramid>> pyramids;
  int calls = 0;
  const PyramidSource source = [&](const rvio::Image& image, int levels) {
    ++calls;
    auto& p = pyramids[image.t_ns];
    if (!p) {
      p = std::make_shared<vision::ImagePyramid>();
      p->build(image.gray, levels);
    }
    return std::shared_ptr<const vision::ImagePyramid>(p);
  };
  b.setPyramidSource(source);
  c.setPyramidSource(source);
  const int images = flyWobble(cfg, {&own, &b, &c});
  EXPECT_EQ(calls, 2 * images);
  EXPECT_EQ(static_cast<int>(pyramids.size()), images);
  ASSERT_TRUE(own.latest() && b.latest() && c.latest());
  EXPECT_GT(own.latest()->features.size(), 5u);
  for (const Odometry* e : {&b, &c}) {
    EXPECT_EQ(e->latest()->p_IB_I, own.latest()->p_IB_I);
    EXPECT_EQ(e->latest()->q_IB.coeffs(), own.latest()->q_IB.coeffs());
    EXPECT_EQ(e->latest()->covariance, own.latest()->covariance);
  }
}

TEST(Odometry, APyramidOfAnotherImageFromTheSourceIsNotUsed) {
  // A source giving the wrong image's pyramid (another buffer) or the wrong levels: the estimator
  // builds its own, so the estimates do not change.
  const EstimatorConfig cfg = smallConfig();
  const OdometryConfig vio = OdometryConfig::preset("vio", cfg);
  Odometry own(vio), fooled(vio);
  const cv::Mat other = stillView(cfg).clone();
  fooled.setPyramidSource([&](const rvio::Image&, int levels) {
    auto p = std::make_shared<vision::ImagePyramid>();
    p->build(cv::Mat(other.size(), CV_8UC1, cv::Scalar(9)), levels);
    return std::shared_ptr<const vision::ImagePyramid>(p);
  });
  for (Odometry* e : {&own, &fooled}) {
    for (int k = 0; k <= 200; ++k) e->addImu(still(secondsToNs(0.005 * k)));
    e->addImage(rvio::Image{secondsToNs(0.8), stillView(cfg)});
  }
  EXPECT_GT(own.health().features_active, 5);
  EXPECT_EQ(fooled.health().features_active, own.health().features_active);
  EXPECT_EQ(fooled.latest()->covariance, own.latest()->covariance);
}
