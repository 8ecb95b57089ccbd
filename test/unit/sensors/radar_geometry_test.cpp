// Tests for sensors/include/rvio/sensors/radar/radar_geometry.h: the rigid-body radar velocity
// and the radial speed against central differences in time, the Doppler wrap.
#include "rvio/sensors/radar/radar_geometry.h"

#include <gtest/gtest.h>

#include "support/jacobian_check.h"

namespace rvio::sensors {
namespace {

Eigen::Matrix3d expSo3(const Eigen::Vector3d& phi) {
  const double a = phi.norm();
  if (a < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, phi / a).toRotationMatrix();
}

TEST(RadarGeometry, RadarVelocityMatchesFiniteDifferenceOfRadarPosition) {
  const Eigen::Quaterniond q_BR(Eigen::AngleAxisd(0.8, Eigen::Vector3d(0.2, 1, -0.4).normalized()));
  const Eigen::Vector3d p_BR_B(0.12, -0.05, 0.3);
  const Eigen::Matrix3d R0 =
      Eigen::AngleAxisd(-1.1, Eigen::Vector3d(1, 0.3, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d p0(3, -2, 1), v_I(1.5, -0.7, 0.4), w_B(0.9, -1.3, 2.1);
  // body: p_IB(t) = p0 + v_I t, R_IB(t) = R0 Exp(ω_B t); radar origin p_IR(t) = p_IB + R_IB p_BR_B
  // and in the radar axes at t = 0: R_IR(0)ᵀ p_IR(t), whose rate at t = 0 is v_R
  const Eigen::Matrix3d R_IR0 = R0 * q_BR.toRotationMatrix();
  auto p_IR_R = [&](const Eigen::Matrix<double, 1, 1>& t) -> Eigen::Vector3d {
    return R_IR0.transpose() * (p0 + v_I * t(0) + R0 * expSo3(w_B * t(0)) * p_BR_B);
  };
  const Eigen::Vector3d v_R = radarVelocity_R(q_BR, p_BR_B, R0.transpose() * v_I, w_B);
  EXPECT_JACOBIAN_NEAR("v_R", v_R, p_IR_R, Eigen::Matrix<double, 1, 1>::Zero(), 1e-8);
}

TEST(RadarGeometry, RadialSpeedIsRangeRate) {
  // target at p, radar moving at v: d|p - x(t)|/dt = -μᵀ v
  const Eigen::Vector3d p(4, 1, -0.5), v(1.2, 0.3, -0.8), vt(0.1, -0.4, 0.2);
  auto range = [&](const Eigen::Matrix<double, 1, 1>& t) {
    return ((p + vt * t(0)) - v * t(0)).norm();
  };
  EXPECT_JACOBIAN_NEAR("range rate",
                       Eigen::Matrix<double, 1, 1>::Constant(radialSpeed(p.normalized(), v, vt)),
                       range,
                       Eigen::Matrix<double, 1, 1>::Zero(),
                       1e-8);
}

TEST(RadarGeometry, DopplerWrapsIntoNyquistInterval) {
  const double vmax = 3.995;
  EXPECT_NEAR(wrapDoppler(-5.0, vmax), 2.99, 1e-12);
  EXPECT_NEAR(wrapDoppler(5.0, vmax), -2.99, 1e-12);
  EXPECT_NEAR(wrapDoppler(-2.0, vmax), -2.0, 1e-12);
  EXPECT_NEAR(wrapDoppler(11.4, vmax), 11.4 - 7.99, 1e-12);
  EXPECT_NEAR(wrapDoppler(vmax, vmax), -vmax, 1e-12);  // [−v_max, v_max)
  EXPECT_NEAR(wrapDoppler(-vmax, vmax), -vmax, 1e-12);
  for (double v = -20; v < 20; v += 0.37) {
    const double w = wrapDoppler(v, vmax);
    EXPECT_GE(w, -vmax);
    EXPECT_LT(w, vmax);
    EXPECT_NEAR(std::remainder(v - w, 2 * vmax), 0.0, 1e-9);
  }
}

TEST(RadarGeometry, SineSpaceRoundTrip) {
  const Eigen::Vector3d mu = Eigen::Vector3d(3, -1, 0.7).normalized();
  EXPECT_LT((bearingFromSine(mu.y(), mu.z()) - mu).norm(), 1e-12);
  EXPECT_NEAR(azimuth(mu), std::atan2(-1.0, 3.0), 1e-12);
  EXPECT_NEAR(elevation(mu), std::asin(mu.z()), 1e-12);
}

}  // namespace
}  // namespace rvio::sensors
