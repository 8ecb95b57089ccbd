// Held radar extrinsics (doppler_update.h) and the excitation gate that decides them
// (extrinsics_excitation.h): σ₂ against analytic cases, the windowed median, a held scan equal to
// the generic IEKF with the extrinsic Jacobian blocks zeroed (their mean and covariance block
// untouched even when correlated), an unheld scan updating them; and the bearing-noise variance
// against its formula.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "rvio/estimator/math/so3.h"
#include "rvio/estimator/radar/doppler_update.h"
#include "rvio/estimator/radar/extrinsics_excitation.h"
#include "rvio/estimator/update/iekf_update.h"
#include "support/filter_fixtures.h"
#include "support/matrix_near.h"

namespace rvio::estimator::radar {
namespace {

RadarPoint pointAt(const FilterState& truth, const Vec3& p_R, const Vec3& omega_bar_B) {
  RadarPoint p;
  p.p_R = p_R;
  p.snr_db = 18.0;
  const DopplerModelInput in{truth.nav.v_B, truth.nav.gyr_bias, omega_bar_B, truth.radar.p_BS_B,
                             truth.radar.q_BS};
  p.v_r = predictRadialSpeed(p_R.normalized(), in);
  return p;
}

Vec3 bearing(double az_deg, double el_deg) {
  const double az = az_deg * M_PI / 180.0, el = el_deg * M_PI / 180.0;
  return Vec3(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
}

// A grid of cols × rows bearings from (az0, el0) in steps (daz, del) degrees, point i at range
// r0 + dr·i, with the true radial speeds.
RadarScan gridScan(const FilterState& truth, const Vec3& omega, double az0, double daz, int cols,
                   double el0, double del, int rows, double r0, double dr) {
  RadarScan scan;
  for (int i = 0; i < cols * rows; ++i) {
    const Vec3 mu = bearing(az0 + daz * (i % cols), el0 + del * (i / cols));
    scan.points.push_back(pointAt(truth, (r0 + dr * i) * mu, omega));
  }
  return scan;
}

// Ground ahead, as over a field: bearings within a few degrees of (0°, −50°).
RadarScan narrowScan(const FilterState& truth, const Vec3& omega) {
  return gridScan(truth, omega, -4.0, 8.0 / 3.0, 4, -52.0, 2.0, 3, 6.0, 0.2);
}

// Trees all around: ±50° in azimuth, ±40° in elevation.
RadarScan wideScan(const FilterState& truth, const Vec3& omega) {
  return gridScan(truth, omega, -50.0, 25.0, 5, -40.0, 20.0, 5, 3.0, 0.3);
}

// A filter whose velocity and radar rotation are off the truth, extrinsics uncertain.
FilterState perturbed(const FilterState& truth, bool correlated) {
  FilterState x = truth;
  x.nav.v_B += Vec3(0.2, -0.1, 0.05);
  x.radar.q_BS = (x.radar.q_BS * expQuat(Vec3(0.03, -0.02, 0.04))).normalized();
  if (!correlated) {
    const int n = x.layout.dim(), c0 = x.layout.radarPos();
    x.P.block(c0, 0, 6, n).setZero();
    x.P.block(0, c0, n, 6).setZero();
    x.P.block(c0, c0, 3, 3) = 1e-4 * Mat3::Identity();
    x.P.block(c0 + 3, c0 + 3, 3, 3) = 1e-2 * Mat3::Identity();
  }
  return x;
}

double minEigenvalue(const Eigen::MatrixXd& P) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff();
}

TEST(BearingSpread, SymmetricCrossGivesSOverRootTwo) {
  // μ = (c, ±s, 0), (c, 0, ±s): mean (c, 0, 0), covariance diag(0, s²/2, s²/2)
  for (double s : {0.05, 0.2, 0.5}) {
    const double c = std::sqrt(1.0 - s * s);
    RadarScan scan;
    for (const Vec3& mu : {Vec3(c, s, 0), Vec3(c, -s, 0), Vec3(c, 0, s), Vec3(c, 0, -s)}) {
      RadarPoint p;
      p.p_R = 7.0 * mu;
      scan.points.push_back(p);
    }
    EXPECT_NEAR(bearingSpread(scan, RadarPointFilter{}), s / std::sqrt(2.0), 1e-12) << s;
  }
}

TEST(BearingSpread, AnArcHasNoSecondDirectionAndFilteredOrFewPointsCountZero) {
  RadarScan arc;  // one elevation, azimuths spread: the second direction is the arc's sag only
  for (int i = 0; i < 9; ++i) {
    RadarPoint p;
    p.p_R = 5.0 * bearing(-8.0 + 2.0 * i, 0.0);
    arc.points.push_back(p);
  }
  EXPECT_LT(bearingSpread(arc, RadarPointFilter{}), 0.01);

  RadarScan few;
  for (const Vec3& mu : {bearing(-40, -30), bearing(40, 30)}) {
    RadarPoint p;
    p.p_R = 4.0 * mu;
    few.points.push_back(p);
  }
  EXPECT_EQ(bearingSpread(few, RadarPointFilter{}), 0.0);
  RadarPoint behind;  // filtered: not counted, so still two points
  behind.p_R = Vec3(-3.0, 1.0, 0.0);
  few.points.push_back(behind);
  EXPECT_EQ(bearingSpread(few, RadarPointFilter{}), 0.0);
}

TEST(DopplerExtrinsicsGate, NarrowScanEqualsTheIekfWithTheExtrinsicBlocksZeroed) {
  const FilterState truth = test::randomState(3, true, 21);
  FilterState x = perturbed(truth, false);
  const Vec3 omega(0.2, -0.1, 0.3);
  const RadarScan scan = narrowScan(truth, omega);
  DopplerUpdateConfig config;
  config.chi2_gate = 0.0;
  ASSERT_LT(bearingSpread(scan, config.filter), ExtrinsicsExcitationConfig{}.min_bearing_spread);

  // the generic IEKF on the stacked scan, the extrinsic columns of H zeroed
  FilterState generic = x;
  IekfOptions options;
  options.max_iterations = 50;
  options.stop_norm = 1e-12;
  options.chi2_threshold = 0.0;
  const int c0 = x.layout.radarPos();
  const int m = static_cast<int>(scan.points.size());
  const UpdateResult res = iekfUpdate(
      generic, config.noise_variance * Eigen::MatrixXd::Identity(m, m),
      [&](const FilterState& s, Eigen::VectorXd& r, Eigen::MatrixXd& H) {
        r.resize(m);
        H.setZero(m, s.layout.dim());
        for (int i = 0; i < m; ++i) {
          Eigen::RowVectorXd row;
          r(i) = dopplerResidual(s, {}, scan.points[i].p_R.normalized(), scan.points[i].v_r,
                                 omega, &row);
          row.segment(c0, 6).setZero();
          H.row(i) = row;
        }
        return true;
      },
      options);
  ASSERT_EQ(res.status, UpdateStatus::kAccepted);

  const FilterState before = x;
  const DopplerScanStats stats = updateDopplerScan(x, scan, omega, {}, config, true);
  EXPECT_TRUE(stats.extrinsics_held);
  ASSERT_EQ(stats.accepted, m);
  // sequential per-point and stacked updates agree up to the per-point relinearisation
  EXPECT_LT(x.boxMinus(generic).norm(), 1e-4);
  EXPECT_MATRIX_NEAR("P", x.P, generic.P, 1e-6);
  EXPECT_LT(x.radar.q_BS.angularDistance(before.radar.q_BS), 1e-15);  // Exp(0): rounding only
  EXPECT_EQ(x.radar.p_BS_B, before.radar.p_BS_B);
  EXPECT_LT((x.nav.v_B - truth.nav.v_B).norm(), (before.nav.v_B - truth.nav.v_B).norm());
}

TEST(DopplerExtrinsicsGate, HeldExtrinsicsStayPutEvenWhenCorrelatedAndPStaysPositive) {
  const FilterState truth = test::randomState(3, true, 22);
  FilterState x = perturbed(truth, true);  // randomState's dense P: extrinsics correlated
  const Vec3 omega(0.1, 0.2, -0.2);
  const FilterState before = x;
  const DopplerScanStats stats =
      updateDopplerScan(x, narrowScan(truth, omega), omega, {}, DopplerUpdateConfig{}, true);
  ASSERT_TRUE(stats.extrinsics_held);
  ASSERT_GT(stats.accepted, 0);
  const int c0 = x.layout.radarPos();
  EXPECT_LT(x.radar.q_BS.angularDistance(before.radar.q_BS), 1e-15);
  EXPECT_EQ(x.radar.p_BS_B, before.radar.p_BS_B);
  EXPECT_MATRIX_NEAR(
      "P of the extrinsics", x.P.block(c0, c0, 6, 6), before.P.block(c0, c0, 6, 6), 1e-15);
  EXPECT_GT(minEigenvalue(x.P), -1e-12);
  const auto velocityTrace = [](const FilterState& s) {
    return s.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel).trace();
  };
  EXPECT_LT(velocityTrace(x), velocityTrace(before));
}

// With correlated extrinsics the held update is the Schmidt filter: the other states get the
// optimal Kalman update of the model with the extrinsic blocks zeroed (same gain, same S), only
// the extrinsic rows of the gain are dropped. One point and one iteration: exact.
TEST(DopplerExtrinsicsGate, HeldUpdateGivesTheOtherStatesTheKalmanUpdateOfTheZeroedModel) {
  const FilterState truth = test::randomState(2, true, 26);
  FilterState x = perturbed(truth, true);
  const Vec3 omega(0.3, -0.2, 0.1);
  RadarScan scan;
  scan.points.push_back(pointAt(truth, Vec3(5.0, 0.8, -3.0), omega));
  DopplerUpdateConfig config;
  config.chi2_gate = 0.0;
  config.max_iterations = 1;

  FilterState generic = x;
  IekfOptions options;
  options.max_iterations = 1;
  options.chi2_threshold = 0.0;
  const int c0 = x.layout.radarPos();
  const Vec3 mu = scan.points[0].p_R.normalized();
  ASSERT_EQ(iekfUpdate(
                generic, Eigen::MatrixXd::Constant(1, 1, config.noise_variance),
                [&](const FilterState& s, Eigen::VectorXd& r, Eigen::MatrixXd& H) {
                  Eigen::RowVectorXd row;
                  r.resize(1);
                  r(0) = dopplerResidual(s, {}, mu, scan.points[0].v_r, omega, &row);
                  row.segment(c0, 6).setZero();
                  H = row;
                  return true;
                },
                options)
                .status,
            UpdateStatus::kAccepted);

  const DopplerScanStats stats = updateDopplerScan(x, scan, omega, {}, config, true);
  ASSERT_EQ(stats.accepted, 1);
  EXPECT_LT((x.nav.v_B - generic.nav.v_B).norm(), 1e-12);
  EXPECT_LT((x.nav.gyr_bias - generic.nav.gyr_bias).norm(), 1e-12);
  EXPECT_MATRIX_NEAR(
      "P of the other states", x.P.topLeftCorner(c0, c0), generic.P.topLeftCorner(c0, c0), 1e-12);
}

TEST(DopplerExtrinsicsGate, UnheldScanUpdatesTheRotation) {
  const FilterState truth = test::randomState(3, true, 23);
  const Vec3 omega(0.2, 0.1, 0.1);
  FilterState x = perturbed(truth, false);  // a known velocity: the rotation is what is wrong
  x.nav.v_B = truth.nav.v_B;
  x.P.block(StateLayout::kVel, 0, 3, x.layout.dim()).setZero();
  x.P.block(0, StateLayout::kVel, x.layout.dim(), 3).setZero();
  x.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel) = 1e-6 * Mat3::Identity();
  const double before = x.radar.q_BS.angularDistance(truth.radar.q_BS);
  const DopplerScanStats stats =
      updateDopplerScan(x, wideScan(truth, omega), omega, {}, DopplerUpdateConfig{});
  EXPECT_FALSE(stats.extrinsics_held);
  EXPECT_LT(x.radar.q_BS.angularDistance(truth.radar.q_BS), 0.8 * before);
}

TEST(ExtrinsicsExcitationGate, HoldsUntilTheMedianSpreadOfTheWindowIsWide) {
  const FilterState truth = test::randomState(0, true, 24);
  const RadarScan narrow = narrowScan(truth, Vec3::Zero()), wide = wideScan(truth, Vec3::Zero());
  const RadarPointFilter filter;
  ASSERT_LT(bearingSpread(narrow, filter), 0.1);
  ASSERT_GT(bearingSpread(wide, filter), 0.3);

  ExtrinsicsExcitationGate gate({0.15, 5});
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(gate.holdExtrinsics(narrow, filter)) << i;
  EXPECT_TRUE(gate.holdExtrinsics(wide, filter));  // one wide scan in five: median narrow
  EXPECT_TRUE(gate.holdExtrinsics(wide, filter));
  EXPECT_FALSE(gate.holdExtrinsics(wide, filter));  // three of five wide
  EXPECT_NEAR(gate.medianSpread(), bearingSpread(wide, filter), 1e-15);
  for (int i = 0; i < 2; ++i) EXPECT_FALSE(gate.holdExtrinsics(wide, filter));
  for (int i = 0; i < 2; ++i) EXPECT_FALSE(gate.holdExtrinsics(narrow, filter));
  EXPECT_TRUE(gate.holdExtrinsics(narrow, filter));  // the window forgets: three narrow of five

  ExtrinsicsExcitationGate paper({0.0, 5});  // off: never holds
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(paper.holdExtrinsics(narrow, filter));
}

TEST(ExtrinsicsExcitationGate, MedianOfAnEvenWindowAveragesTheMiddlePair) {
  const FilterState truth = test::randomState(0, true, 25);
  const RadarScan narrow = narrowScan(truth, Vec3::Zero()), wide = wideScan(truth, Vec3::Zero());
  const RadarPointFilter filter;
  ExtrinsicsExcitationGate gate({0.15, 4});
  gate.holdExtrinsics(narrow, filter);
  gate.holdExtrinsics(wide, filter);
  EXPECT_NEAR(gate.medianSpread(),
              0.5 * (bearingSpread(narrow, filter) + bearingSpread(wide, filter)), 1e-15);
}

TEST(DopplerBearingNoise, VarianceIsResolutionOverTwoSnrTimesTheCrossingSpeed) {
  DopplerUpdateConfig config;
  const Vec3 mu = Vec3::UnitX(), v_R(3.0, 4.0, -1.0);  // crossing speed² 17
  EXPECT_EQ(bearingNoiseVariance(config, 15.0), 0.0);  // off by default: the paper's model
  EXPECT_EQ(pointNoiseVariance(config, mu, 15.0, v_R), config.noise_variance);
  config.angular_resolution_deg = 29.0;
  const double sigma2 = std::pow(std::sin(29.0 * M_PI / 180.0), 2) / (2.0 * std::pow(10.0, 1.5));
  EXPECT_NEAR(bearingNoiseVariance(config, 15.0), sigma2, 1e-15);
  EXPECT_NEAR(pointNoiseVariance(config, mu, 15.0, v_R), config.noise_variance + 17.0 * sigma2,
              1e-14);
  // a ray along the velocity has no crossing speed: no bearing term
  EXPECT_NEAR(pointNoiseVariance(config, v_R.normalized(), 15.0, v_R), config.noise_variance,
              1e-15);
}

}  // namespace
}  // namespace rvio::estimator::radar
