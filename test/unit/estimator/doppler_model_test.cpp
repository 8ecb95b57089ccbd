// The Doppler model: value against the convention, the four Jacobian blocks against central
// differences at random states and the pre-filter in radians.
#include "rvio/estimator/radar/doppler_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rvio/estimator/math/so3.h"
#include "rvio/core/random.h"

namespace rvio::estimator::radar {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

Vector3d randomVector(const rvio::RandomStream& rng, uint64_t index, double scale) {
  return scale * Vector3d(rng.normal(index, 0), rng.normal(index, 1), rng.normal(index, 2));
}

DopplerModelInput randomInput(const rvio::RandomStream& rng, uint64_t k) {
  DopplerModelInput x;
  x.v_B = randomVector(rng, 10 * k + 0, 3.0);
  x.b_g = randomVector(rng, 10 * k + 1, 0.05);
  x.omega_bar_B = randomVector(rng, 10 * k + 2, 1.5);
  x.p_BR_B = randomVector(rng, 10 * k + 3, 0.3);
  x.q_BR = expQuat(randomVector(rng, 10 * k + 4, 1.5));
  return x;
}

// Central difference of h along one direction of one block, with `apply` perturbing a copy.
template <class Apply>
Eigen::RowVector3d numericBlock(const Vector3d& mu, const DopplerModelInput& x, Apply apply) {
  constexpr double kStep = 1e-6;
  Eigen::RowVector3d J;
  for (int i = 0; i < 3; ++i) {
    DopplerModelInput plus = x, minus = x;
    apply(plus, kStep * Vector3d::Unit(i));
    apply(minus, -kStep * Vector3d::Unit(i));
    J(i) = (predictRadialSpeed(mu, plus) - predictRadialSpeed(mu, minus)) / (2.0 * kStep);
  }
  return J;
}

TEST(DopplerModel, ValueFollowsTheRadialSpeedConvention) {
  // Radar moving forward along its boresight towards a target straight ahead: approaching,
  // so the range rate is negative.
  DopplerModelInput x;
  x.v_B = Vector3d(2.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(predictRadialSpeed(Vector3d::UnitX(), x), -2.0);
  // Pure rotation about z with a lever arm along x: the radar moves along +y of B.
  x.v_B.setZero();
  x.omega_bar_B = Vector3d(0.0, 0.0, 1.0);
  x.b_g = Vector3d(0.0, 0.0, 0.25);
  x.p_BR_B = Vector3d(0.4, 0.0, 0.0);
  EXPECT_NEAR(predictRadialSpeed(Vector3d::UnitY(), x), -0.75 * 0.4, 1e-15);
  // A radar yawed by +90° sees the body's +y as its +x.
  x.q_BR = Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  EXPECT_NEAR(predictRadialSpeed(Vector3d::UnitX(), x), -0.75 * 0.4, 1e-12);
}

TEST(DopplerModel, AllFourJacobianBlocksMatchCentralDifferences) {
  const rvio::RandomStream rng(7, "doppler_jacobian_test");
  constexpr double kTol = 1e-7;
  for (uint64_t k = 0; k < 200; ++k) {
    const DopplerModelInput x = randomInput(rng, k);
    const Vector3d mu = randomVector(rng, 10 * k + 5, 1.0).normalized();
    DopplerJacobians J;
    predictRadialSpeed(mu, x, &J);

    const auto dv =
        numericBlock(mu, x, [](DopplerModelInput& s, const Vector3d& d) { s.v_B += d; });
    const auto dbg =
        numericBlock(mu, x, [](DopplerModelInput& s, const Vector3d& d) { s.b_g += d; });
    const auto dp =
        numericBlock(mu, x, [](DopplerModelInput& s, const Vector3d& d) { s.p_BR_B += d; });
    const auto dth = numericBlock(
        mu, x, [](DopplerModelInput& s, const Vector3d& d) { s.q_BR = s.q_BR * expQuat(d); });

    ASSERT_LT((J.d_v_B - dv).cwiseAbs().maxCoeff(), kTol) << "velocity block, state " << k;
    ASSERT_LT((J.d_b_g - dbg).cwiseAbs().maxCoeff(), kTol) << "gyro-bias block, state " << k;
    ASSERT_LT((J.d_p_BR_B - dp).cwiseAbs().maxCoeff(), kTol) << "lever-arm block, state " << k;
    ASSERT_LT((J.d_theta_BR - dth).cwiseAbs().maxCoeff(), kTol) << "rotation block, state " << k;
  }
}

TEST(DopplerModel, LeftPerturbationWouldGiveADifferentRotationBlock) {
  // Guards the documented side: the right-side block differs from a left-side difference.
  const rvio::RandomStream rng(8, "doppler_side_test");
  const DopplerModelInput x = randomInput(rng, 0);
  const Vector3d mu = randomVector(rng, 99, 1.0).normalized();
  DopplerJacobians J;
  predictRadialSpeed(mu, x, &J);
  const auto left = numericBlock(
      mu, x, [](DopplerModelInput& s, const Vector3d& d) { s.q_BR = expQuat(d) * s.q_BR; });
  EXPECT_GT((J.d_theta_BR - left).norm(), 1e-3);
}

RadarPoint pointAt(double range, double azimuth_deg, double elevation_deg, double snr = 20.0) {
  const double az = azimuth_deg * M_PI / 180.0, el = elevation_deg * M_PI / 180.0;
  RadarPoint p;
  p.p_R = range * Vector3d(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  p.snr_db = snr;
  return p;
}

TEST(RadarPointFilter, AngleLimitsAreInRadiansAndActuallyReject) {
  const RadarPointFilter filter;
  EXPECT_TRUE(filter.accepts(pointAt(5.0, 59.0, 0.0)));
  EXPECT_FALSE(filter.accepts(pointAt(5.0, 61.0, 0.0)));  // the released code would accept this
  EXPECT_FALSE(filter.accepts(pointAt(5.0, -61.0, 0.0)));
  EXPECT_TRUE(filter.accepts(pointAt(5.0, 0.0, -59.0)));
  EXPECT_FALSE(filter.accepts(pointAt(5.0, 0.0, 61.0)));
  EXPECT_FALSE(filter.accepts(pointAt(5.0, 170.0, 0.0)));  // behind the radar
}

TEST(RadarPointFilter, RangeSnrAndNonFiniteInput) {
  RadarPointFilter filter;
  filter.snr_min_db = 5.0;
  EXPECT_FALSE(filter.accepts(pointAt(0.05, 0.0, 0.0)));
  EXPECT_TRUE(filter.accepts(pointAt(0.2, 0.0, 0.0)));
  EXPECT_FALSE(filter.accepts(pointAt(5.0, 0.0, 0.0, 4.0)));
  RadarPoint bad = pointAt(5.0, 0.0, 0.0);
  bad.v_r = std::nan("");
  EXPECT_FALSE(filter.accepts(bad));
  bad = pointAt(5.0, 0.0, 0.0);
  bad.p_R.y() = INFINITY;
  EXPECT_FALSE(filter.accepts(bad));
}

}  // namespace
}  // namespace rvio::estimator::radar
