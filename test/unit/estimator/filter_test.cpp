// Tests for estimator/src/filter.cpp's propagation: IMU-only motion against analytic solutions,
// a stationary IMU, intervals the IMU does not cover.
#include "rvio/estimator/filter.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "rvio/core/conventions.h"

using namespace rvio::estimator;

namespace {

FilterConfig testConfig() {
  FilterConfig c;
  c.max_features = 0;
  return c;
}

ImuBuffer constantImu(const Vec3& acc, const Vec3& gyr, double seconds, double rate_hz) {
  ImuBuffer b;
  const int n = static_cast<int>(seconds * rate_hz) + 1;
  for (int k = 0; k < n; ++k) {
    rvio::ImuSample s;
    s.t_ns = rvio::secondsToNs(k / rate_hz);
    s.acc_B = acc;
    s.gyr_B = gyr;
    b.push(s);
  }
  return b;
}

}  // namespace

TEST(FilterPropagation, ImuOnlyConstantAccelerationMatchesAnalytic) {
  const Vec3 a_I(0.5, -0.2, 0.3);
  const Vec3 acc_B = a_I + Vec3(0, 0, rvio::kGravity);  // body axes = world axes
  const ImuBuffer imu = constantImu(acc_B, Vec3::Zero(), 4.0, 200.0);
  Filter filter(testConfig());
  filter.initialize(0, Vec3(0, 0, 1));
  for (int k = 1; k <= 40; ++k) ASSERT_TRUE(filter.propagateTo(imu, rvio::secondsToNs(0.1 * k)));
  const double t = 4.0;
  const NavState& n = filter.state().nav;
  EXPECT_LT((n.v_B - a_I * t).norm(), 1e-9);
  // Euler position integration: error O(dt) · v; 200 Hz gives < 1 cm over 4 s.
  EXPECT_LT((n.p_IB_I - 0.5 * a_I * t * t).norm(), 0.01);
}

TEST(FilterPropagation, ImuOnlyCoordinatedTurnMatchesCircle) {
  const double speed = 2.0, rate = 0.5;
  const Vec3 w(0, 0, rate), v(speed, 0, 0);
  const Vec3 acc_B = w.cross(v) + Vec3(0, 0, rvio::kGravity);
  const ImuBuffer imu = constantImu(acc_B, w, 6.0, 1000.0);
  Filter filter(testConfig());
  filter.initialize(0, Vec3(0, 0, 1));
  filter.state().nav.v_B = v;
  ASSERT_TRUE(filter.propagateTo(imu, rvio::secondsToNs(6.0)));
  const double t = 6.0, radius = speed / rate;
  const Vec3 expected(radius * std::sin(rate * t), radius * (1 - std::cos(rate * t)), 0);
  const NavState& n = filter.state().nav;
  EXPECT_LT((n.p_IB_I - expected).norm(), 0.02) << n.p_IB_I.transpose();
  EXPECT_LT((n.v_B - v).norm(), 1e-3);
  EXPECT_NEAR(logQuat(n.q_IB).z(), rate * t, 1e-9);
}

TEST(FilterPropagation, StationaryTiltedImuStaysStill) {
  const Quat q_IB = expQuat(Vec3(0.3, -0.2, 0.0));
  const Vec3 acc_B = q_IB.conjugate() * Vec3(0, 0, rvio::kGravity);
  const ImuBuffer imu = constantImu(acc_B, Vec3::Zero(), 10.0, 200.0);
  FilterConfig c = testConfig();
  Filter filter(c);
  filter.initialize(0, acc_B);
  for (int k = 1; k <= 100; ++k) ASSERT_TRUE(filter.propagateTo(imu, rvio::secondsToNs(0.1 * k)));
  const NavState& n = filter.state().nav;
  EXPECT_LT(n.p_IB_I.norm(), 1e-9);
  EXPECT_LT(n.v_B.norm(), 1e-9);
  // Roll and pitch from gravity alignment: R_IB f points up.
  EXPECT_LT(((n.q_IB * acc_B).normalized() - Vec3::UnitZ()).norm(), 1e-12);
  // The covariance grows, stays symmetric and positive definite.
  const MatX& P = filter.state().P;
  EXPECT_LT((P - P.transpose()).norm(), 1e-15);
  EXPECT_GT(P(0, 0), c.init.pos);
  Eigen::SelfAdjointEigenSolver<MatX> es(P.topLeftCorner(15, 15));
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

TEST(FilterPropagation, RefusesIntervalsTheImuDoesNotCover) {
  const ImuBuffer imu = constantImu(Vec3(0, 0, rvio::kGravity), Vec3::Zero(), 1.0, 100.0);
  Filter filter(testConfig());
  filter.initialize(rvio::secondsToNs(0.5), Vec3(0, 0, 1));
  EXPECT_FALSE(filter.propagateTo(imu, rvio::secondsToNs(2.0)));
  EXPECT_FALSE(filter.propagateTo(imu, rvio::secondsToNs(0.4)));
  EXPECT_TRUE(filter.propagateTo(imu, rvio::secondsToNs(0.9)));
}
