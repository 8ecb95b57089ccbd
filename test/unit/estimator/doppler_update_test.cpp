// Tests for estimator/src/radar/doppler_update.cpp, the per-point Doppler IEKF update on the filter
// state: whole-state numerical Jacobian, agreement with the generic IEKF, zero innovation on a
// noise-free scan, gating of outliers and the information a one- or two-point scan still gives.
#include "rvio/estimator/radar/doppler_update.h"

#include <gtest/gtest.h>

#include "rvio/estimator/math/so3.h"
#include "rvio/estimator/update/iekf_update.h"
#include "support/filter_fixtures.h"
#include "support/jacobian_check.h"

namespace rvio::estimator::radar {
namespace {

RadarPoint pointFor(const FilterState& x,
                    const SensorExtrinsics& radar,
                    const Vec3& p_R,
                    const Vec3& omega_bar_B,
                    double error = 0.0) {
  RadarPoint p;
  p.p_R = p_R;
  p.snr_db = 20.0;
  const DopplerModelInput in{x.nav.v_B, x.nav.gyr_bias, omega_bar_B, radar.p_BS_B, radar.q_BS};
  p.v_r = predictRadialSpeed(p_R.normalized(), in) + error;
  return p;
}

// Points spread over ±50° of the boresight, 3-12 m away.
std::vector<Vec3> fieldOfViewPoints(int n) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double az = (-50.0 + 100.0 * ((i * 7) % n) / n) * M_PI / 180.0;
    const double el = (-40.0 + 80.0 * ((i * 3) % n) / n) * M_PI / 180.0;
    out.push_back((3.0 + 0.3 * i) *
                  Vec3(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el)));
  }
  return out;
}

// With the radar extrinsics in the state (their columns of H) or fixed (given apart).
class DopplerUpdateRadarBlock : public ::testing::TestWithParam<bool> {};

TEST_P(DopplerUpdateRadarBlock, JacobianRowMatchesNumericalDerivativeOverTheWholeState) {
  const bool radar_block = GetParam();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const FilterState x = test::randomState(4, radar_block, seed);
    SensorExtrinsics fixed;
    fixed.q_BS = expQuat(Vec3(0.1, -0.4, 0.3));
    fixed.p_BS_B = Vec3(0.05, 0.1, -0.02);
    const Vec3 mu = Vec3(1.0, 0.3 * seed / 20.0, -0.2).normalized();
    const Vec3 omega(0.4, -0.7, 1.1);
    Eigen::RowVectorXd H;
    dopplerResidual(x, fixed, mu, 0.7, omega, &H);
    ASSERT_MANIFOLD_JACOBIAN_NEAR(
        "H, seed " + std::to_string(seed),
        H,
        [&](const FilterState& s) { return dopplerResidual(s, fixed, mu, 0.7, omega); },
        x,
        [](const FilterState& s, const Eigen::VectorXd& d) { return s.boxPlus(d); },
        1e-7);
  }
}

INSTANTIATE_TEST_SUITE_P(Extrinsics,
                         DopplerUpdateRadarBlock,
                         ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "InTheState" : "Fixed";
                         });

TEST(DopplerUpdate, OnePointAgreesWithTheGenericIekf) {
  FilterState x = test::randomState(3, true, 5);
  const SensorExtrinsics unused;
  const Vec3 omega(0.2, 0.1, -0.3);
  RadarScan scan;
  scan.points.push_back(pointFor(x, x.radar, Vec3(4.0, 1.0, 0.5), omega, 0.05));
  DopplerUpdateConfig config;
  config.chi2_gate = 0.0;

  FilterState generic = x;
  IekfOptions options;
  options.max_iterations = config.max_iterations;
  options.stop_norm = config.stop_norm;
  options.chi2_threshold = 0.0;
  const Vec3 mu = scan.points[0].p_R.normalized();
  const UpdateResult res = iekfUpdate(
      generic,
      Eigen::MatrixXd::Constant(1, 1, config.noise_variance),
      [&](const FilterState& s, Eigen::VectorXd& r, Eigen::MatrixXd& H) {
        Eigen::RowVectorXd row;
        r.resize(1);
        r(0) = dopplerResidual(s, unused, mu, scan.points[0].v_r, omega, &row);
        H = row;
        return true;
      },
      options);
  ASSERT_EQ(res.status, UpdateStatus::kAccepted);

  const DopplerScanStats stats = updateDopplerScan(x, scan, omega, unused, config);
  ASSERT_EQ(stats.accepted, 1);
  EXPECT_LT(x.boxMinus(generic).norm(), 1e-9);
  EXPECT_MATRIX_NEAR("P", x.P, generic.P, 1e-9);
}

TEST(DopplerUpdate, NoiseFreeScanGivesZeroInnovationAndLeavesTheTruthAlone) {
  FilterState x = test::randomState(5, true, 9);
  const FilterState truth = x;
  const Vec3 omega(0.3, -0.2, 0.5);
  RadarScan scan;
  for (const Vec3& p : fieldOfViewPoints(25)) scan.points.push_back(pointFor(x, x.radar, p, omega));
  for (const RadarPoint& p : scan.points) {
    EXPECT_NEAR(dopplerResidual(x, {}, p.p_R.normalized(), p.v_r, omega), 0.0, 1e-12);
  }
  const DopplerScanStats stats = updateDopplerScan(x, scan, omega, {}, DopplerUpdateConfig{});
  EXPECT_EQ(stats.accepted, 25);
  EXPECT_LT(x.boxMinus(truth).norm(), 1e-10);
  EXPECT_LT(x.P.trace(), truth.P.trace());
}

TEST(DopplerUpdate, InjectedOutliersAreGated) {
  FilterState x = test::randomState(5, true, 13);
  x.P = 1e-3 * Eigen::MatrixXd::Identity(x.layout.dim(), x.layout.dim());  // a settled filter
  const FilterState truth = x;
  const Vec3 omega(0.1, 0.2, -0.1);
  RadarScan scan;
  const std::vector<Vec3> pts = fieldOfViewPoints(40);
  std::vector<int> outliers;
  for (int i = 0; i < 40; ++i) {
    const bool outlier = i >= 15 && i % 5 == 0;  // 5 outliers after 15 good points
    if (outlier) outliers.push_back(i);
    scan.points.push_back(pointFor(x, x.radar, pts[i], omega, outlier ? 1.5 : 0.0));
  }
  const DopplerScanStats stats = updateDopplerScan(x, scan, omega, {}, DopplerUpdateConfig{});
  EXPECT_EQ(stats.gated, 5);
  EXPECT_EQ(stats.accepted, 35);
  for (int i : outliers) {
    EXPECT_EQ(std::count(stats.inliers.begin(), stats.inliers.end(), i), 0) << "outlier " << i;
  }
  EXPECT_LT((x.nav.v_B - truth.nav.v_B).norm(), 1e-6);
}

TEST(DopplerUpdate, PreFilterAndBadPointsAreCounted) {
  FilterState x = test::randomState(2, false, 3);
  RadarScan scan;
  scan.points.push_back(pointFor(x, {}, Vec3(-3.0, 0.0, 0.0), Vec3::Zero()));  // behind
  scan.points.push_back(pointFor(x, {}, Vec3(0.05, 0.0, 0.0), Vec3::Zero()));  // too close
  RadarPoint nan_point = pointFor(x, {}, Vec3(5.0, 0.0, 0.0), Vec3::Zero());
  nan_point.v_r = std::nan("");
  scan.points.push_back(nan_point);
  const FilterState before = x;
  const DopplerScanStats stats =
      updateDopplerScan(x, scan, Vec3::Zero(), {}, DopplerUpdateConfig{});
  EXPECT_EQ(stats.filtered, 3);
  EXPECT_EQ(stats.accepted, 0);
  EXPECT_EQ(x.P, before.P);
}

TEST(DopplerUpdate, TwoPointScanShrinksVelocityCovarianceAlongTheirBearings) {
  FilterState x(StateLayout(0, true));
  x.P = Eigen::MatrixXd::Identity(x.layout.dim(), x.layout.dim()) * 1e-6;
  x.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel) = Mat3::Identity();
  x.nav.v_B = Vec3(2.0, 0.0, 0.0);
  RadarScan scan;
  const Vec3 a = Vec3(1.0, 0.3, 0.0).normalized(), b = Vec3(1.0, -0.3, 0.1).normalized();
  scan.points.push_back(pointFor(x, x.radar, 6.0 * a, Vec3::Zero(), 0.02));
  scan.points.push_back(pointFor(x, x.radar, 8.0 * b, Vec3::Zero(), -0.01));
  const Mat3 before = x.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel);
  const DopplerScanStats stats =
      updateDopplerScan(x, scan, Vec3::Zero(), {}, DopplerUpdateConfig{});
  ASSERT_EQ(stats.accepted, 2);
  const Mat3 after = x.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel);
  for (const Vec3& mu : {a, b}) {
    EXPECT_LT(mu.dot(after * mu), 0.01 * mu.dot(before * mu));  // radar and body axes coincide
  }
  const Vec3 unseen = a.cross(b).normalized();  // no bearing constrains it
  EXPECT_GT(unseen.dot(after * unseen), 0.9 * unseen.dot(before * unseen));
}

}  // namespace
}  // namespace rvio::estimator::radar
