// Tests for estimator/src/radar/ego_velocity.cpp, REVE-style radar ego-velocity: recovery with
// outliers (LSQ and ODR paths), rejection of ill-conditioned and too-small scans, the
// zero-velocity test and the body-velocity transform.
#include "rvio/estimator/radar/ego_velocity.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "rvio/core/random.h"

namespace rvio::estimator::radar {
namespace {

using Eigen::Vector3d;

struct ScanSpec {
  int points = 60;
  double outlier_share = 0.4;
  double sigma_v_r = 0.02;
  double max_azimuth_rad = 50.0 * M_PI / 180.0;
  double max_elevation_rad = 50.0 * M_PI / 180.0;
  uint64_t seed = 3;
};

// Points spread over the field of view; the first `outlier_share` of them (shuffled by index
// parity) have random radial speeds, the rest follow v_r = -mu^T v_R plus noise.
RadarScan syntheticScan(const Vector3d& v_R, const ScanSpec& spec) {
  const rvio::RandomStream rng(spec.seed, "ego_velocity_scan");
  RadarScan scan;
  scan.t_ns = 1'000'000'000;
  const int outliers = static_cast<int>(std::round(spec.outlier_share * spec.points));
  for (int i = 0; i < spec.points; ++i) {
    const uint64_t k = static_cast<uint64_t>(i);
    const double az = spec.max_azimuth_rad * (2.0 * rng.uniform(k, 0) - 1.0);
    const double el = spec.max_elevation_rad * (2.0 * rng.uniform(k, 1) - 1.0);
    const Vector3d mu(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
    RadarPoint p;
    p.p_R = (2.0 + 10.0 * rng.uniform(k, 2)) * mu;
    p.snr_db = 20.0;
    p.v_r = (i % 5 < 2 && i / 5 * 2 + i % 5 < outliers)
                ? 8.0 * (rng.uniform(k, 3) - 0.5)
                : -mu.dot(v_R) + spec.sigma_v_r * rng.normal(k, 4);
    scan.points.push_back(p);
  }
  return scan;
}

int countOutliers(const RadarScan& scan, const Vector3d& v_R) {
  int n = 0;
  for (const RadarPoint& p : scan.points) n += std::abs(p.v_r + p.p_R.normalized().dot(v_R)) > 0.3;
  return n;
}

TEST(EgoVelocity, RansacIterationCountsFromTheNotes) {
  EgoVelocityConfig config;
  EXPECT_EQ(config.ransacIterations(), 56);
  config.success_probability = 0.9999;
  EXPECT_EQ(config.ransacIterations(), 37);
}

TEST(EgoVelocity, RecoversVelocityWithFortyPercentOutliersLeastSquares) {
  const Vector3d v_R(1.2, -0.5, 0.3);  // below the ODR speed: the least-squares path
  const RadarScan scan = syntheticScan(v_R, {});
  ASSERT_GE(countOutliers(scan, v_R), 20);  // the scan really is 40 % (minus lucky) outliers
  const EgoVelocityEstimate est = estimateEgoVelocity(scan, EgoVelocityConfig{});
  ASSERT_EQ(est.status, EgoVelocityStatus::kOk) << toString(est.status);
  EXPECT_FALSE(est.odr_used);
  EXPECT_LT((est.v_R - v_R).norm(), 0.05) << est.v_R.transpose();
  EXPECT_NEAR(static_cast<double>(est.inliers.size()), 36.0, 3.0);
  // the covariance is at least the offsets and symmetric positive definite
  EXPECT_GE(est.P_R(0, 0), 0.05 * 0.05);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(est.P_R).eigenvalues().minCoeff(), 0);
}

TEST(EgoVelocity, RecoversVelocityWithFortyPercentOutliersOdr) {
  const Vector3d v_R(3.5, 1.0, -0.6);
  ScanSpec spec;
  spec.seed = 11;
  const RadarScan scan = syntheticScan(v_R, spec);
  const EgoVelocityEstimate est = estimateEgoVelocity(scan, EgoVelocityConfig{});
  ASSERT_EQ(est.status, EgoVelocityStatus::kOk) << toString(est.status);
  EXPECT_TRUE(est.odr_used);
  EXPECT_LT((est.v_R - v_R).norm(), 0.05) << est.v_R.transpose();
}

TEST(EgoVelocity, SameScanSameResult) {
  const RadarScan scan = syntheticScan(Vector3d(2.0, 0.0, 0.0), {});
  const EgoVelocityEstimate a = estimateEgoVelocity(scan, EgoVelocityConfig{});
  const EgoVelocityEstimate b = estimateEgoVelocity(scan, EgoVelocityConfig{});
  EXPECT_EQ(a.v_R, b.v_R);
  EXPECT_EQ(a.inliers, b.inliers);
}

TEST(EgoVelocity, RejectsAnIllConditionedScan) {
  // every bearing within ±3° of boresight: the lateral velocity is barely observable
  ScanSpec spec;
  spec.outlier_share = 0.0;
  spec.max_azimuth_rad = spec.max_elevation_rad = 3.0 * M_PI / 180.0;
  const EgoVelocityEstimate est =
      estimateEgoVelocity(syntheticScan(Vector3d(2.0, 0.5, 0.1), spec), EgoVelocityConfig{});
  EXPECT_EQ(est.status, EgoVelocityStatus::kIllConditioned) << toString(est.status);
  EXPECT_GT(est.condition_number, 1e3);
  EXPECT_FALSE(est.usable());
}

// Scans of zero to three points: fewer than the four inliers a fit with a covariance needs.
class EgoVelocityFewPoints : public ::testing::TestWithParam<int> {};

TEST_P(EgoVelocityFewPoints, AreRejected) {
  ScanSpec spec;
  spec.points = GetParam();
  spec.outlier_share = 0.0;
  const EgoVelocityEstimate est =
      estimateEgoVelocity(syntheticScan(Vector3d(2.0, 0.5, 0.1), spec), EgoVelocityConfig{});
  EXPECT_EQ(est.status, EgoVelocityStatus::kTooFewPoints);
  EXPECT_FALSE(est.usable());
}

INSTANTIATE_TEST_SUITE_P(ScanSizes,
                         EgoVelocityFewPoints,
                         ::testing::Range(0, 4),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::to_string(info.param) + "Points";
                         });

TEST(EgoVelocity, FilteredPointsDoNotCount) {
  // 30 points, all turned behind the radar (beyond ±60° azimuth): nothing is valid
  ScanSpec spec;
  spec.points = 30;
  spec.outlier_share = 0.0;
  RadarScan scan = syntheticScan(Vector3d(2.0, 0.0, 0.0), spec);
  for (RadarPoint& p : scan.points) p.p_R = Eigen::AngleAxisd(M_PI, Vector3d::UnitZ()) * p.p_R;
  EXPECT_EQ(estimateEgoVelocity(scan, EgoVelocityConfig{}).valid_points, 0);
}

TEST(EgoVelocity, ZeroVelocityDetection) {
  ScanSpec spec;
  spec.outlier_share = 0.2;
  spec.sigma_v_r = 0.005;
  const EgoVelocityEstimate est =
      estimateEgoVelocity(syntheticScan(Vector3d::Zero(), spec), EgoVelocityConfig{});
  ASSERT_EQ(est.status, EgoVelocityStatus::kZeroVelocity);
  EXPECT_EQ(est.v_R, Vector3d::Zero());
  EXPECT_DOUBLE_EQ(est.P_R(1, 1), 0.025 * 0.025);
}

TEST(EgoVelocity, BodyVelocityInvertsTheRadarKinematics) {
  DopplerModelInput x;
  x.v_B = Vector3d(1.0, -2.0, 0.5);
  x.omega_bar_B = Vector3d(0.3, -0.2, 0.9);
  x.p_BR_B = Vector3d(0.1, 0.05, -0.08);
  x.q_BR = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()));
  const Eigen::Matrix3d P_R = Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal();
  const BodyVelocity b =
      bodyVelocityFromRadar(radarVelocity(x), P_R, x.q_BR, x.p_BR_B, x.omega_bar_B);
  EXPECT_LT((b.v_B - x.v_B).norm(), 1e-12);
  EXPECT_NEAR(b.P_B.trace(), 0.06, 1e-12);
  const Eigen::Matrix3d R = x.q_BR.toRotationMatrix();
  EXPECT_LT((b.P_B - R * P_R * R.transpose()).norm(), 1e-15);
}

}  // namespace
}  // namespace rvio::estimator::radar

namespace rvio::estimator::radar {
namespace {

// With noisy bearings (what ODR models) the ODR refinement should beat plain least squares on
// average over many scans.
TEST(EgoVelocity, OdrBeatsLeastSquaresWithNoisyBearings) {
  const rvio::RandomStream rng(5, "odr_bearing_noise");
  const Vector3d v_R(3.0, 1.2, -0.8);
  double err_odr = 0.0, err_lsq = 0.0;
  EgoVelocityConfig with_odr, without_odr;
  without_odr.use_odr = false;
  int n = 0;
  for (uint64_t k = 0; k < 60; ++k) {
    ScanSpec spec;
    spec.seed = 100 + k;
    spec.outlier_share = 0.0;
    spec.sigma_v_r = 0.03;
    RadarScan scan = syntheticScan(v_R, spec);
    for (size_t i = 0; i < scan.points.size(); ++i) {  // 2° bearing noise after the Doppler
      const Vector3d axis(
          rng.normal(1000 * k + i, 0), rng.normal(1000 * k + i, 1), rng.normal(1000 * k + i, 2));
      scan.points[i].p_R = Eigen::AngleAxisd(2.0 * M_PI / 180.0 * axis.norm(), axis.normalized()) *
                           scan.points[i].p_R;
    }
    const EgoVelocityEstimate a = estimateEgoVelocity(scan, with_odr);
    const EgoVelocityEstimate b = estimateEgoVelocity(scan, without_odr);
    if (!a.usable() || !b.usable()) continue;
    ASSERT_TRUE(a.odr_used);
    err_odr += (a.v_R - v_R).squaredNorm();
    err_lsq += (b.v_R - v_R).squaredNorm();
    ++n;
  }
  ASSERT_GT(n, 50);
  std::printf("RMS error over %d scans: ODR %.4f m/s, LSQ %.4f m/s\n",
              n,
              std::sqrt(err_odr / n),
              std::sqrt(err_lsq / n));
  EXPECT_LT(err_odr, err_lsq);
}

}  // namespace
}  // namespace rvio::estimator::radar
