// Tests for estimator/src/radar/doppler_model.cpp: the value against the convention, the four
// Jacobian blocks against central differences at random states and the pre-filter in radians.
#include "rvio/estimator/radar/doppler_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rvio/core/random.h"
#include "rvio/estimator/math/so3.h"
#include "support/jacobian_check.h"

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

// The ⊞ of each block of the input (a copy perturbed); the rotation on the right, as documented.
DopplerModelInput plusVelocity(DopplerModelInput s, const Eigen::VectorXd& d) {
  s.v_B += d;
  return s;
}
DopplerModelInput plusGyroBias(DopplerModelInput s, const Eigen::VectorXd& d) {
  s.b_g += d;
  return s;
}
DopplerModelInput plusLeverArm(DopplerModelInput s, const Eigen::VectorXd& d) {
  s.p_BR_B += d;
  return s;
}
DopplerModelInput plusRotation(DopplerModelInput s, const Eigen::VectorXd& d) {
  s.q_BR = s.q_BR * expQuat(d);
  return s;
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

    const auto h = [&](const DopplerModelInput& s) { return predictRadialSpeed(mu, s); };
    const std::string state = ", state " + std::to_string(k);
    ASSERT_MANIFOLD_JACOBIAN_NEAR("velocity block" + state, J.d_v_B, h, x, plusVelocity, kTol);
    ASSERT_MANIFOLD_JACOBIAN_NEAR("gyro-bias block" + state, J.d_b_g, h, x, plusGyroBias, kTol);
    ASSERT_MANIFOLD_JACOBIAN_NEAR("lever-arm block" + state, J.d_p_BR_B, h, x, plusLeverArm, kTol);
    ASSERT_MANIFOLD_JACOBIAN_NEAR("rotation block" + state, J.d_theta_BR, h, x, plusRotation, kTol);
  }
}

TEST(DopplerModel, LeftPerturbationWouldGiveADifferentRotationBlock) {
  // Guards the documented side: the right-side block differs from a left-side difference.
  const rvio::RandomStream rng(8, "doppler_side_test");
  const DopplerModelInput x = randomInput(rng, 0);
  const Vector3d mu = randomVector(rng, 99, 1.0).normalized();
  DopplerJacobians J;
  predictRadialSpeed(mu, x, &J);
  const Eigen::MatrixXd left = test::centralDifferences(
      [&](const DopplerModelInput& s) { return predictRadialSpeed(mu, s); },
      x,
      [](DopplerModelInput s, const Eigen::VectorXd& d) {
        s.q_BR = expQuat(d) * s.q_BR;
        return s;
      },
      3);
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
