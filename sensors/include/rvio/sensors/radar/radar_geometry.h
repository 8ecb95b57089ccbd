// The measurement quantities of an FMCW radar, as pure functions (harness-notes §2, SPEC §2).
//
//   bearing      μ_R: unit vector from the radar to the target, radar frame (x boresight, y left,
//                z up); azimuth az = atan2(μ_y, μ_x), elevation el = atan2(μ_z, √(μ_x² + μ_y²)).
//   sine space   (u, w) = (μ_y, μ_z): the direction cosines a planar array in the y–z plane
//                measures; the angle FFT bins them uniformly in [−1, 1).
//   radar speed  v_R = R_RB (v_B + ω_B × p_BR_B)            (rigid body B carrying the radar R)
//   radial speed v_r = −μ_Rᵀ (v_R − v_target_R)             (range rate; < 0 when approaching)
//   Doppler wrap v' = ((v + v_max) mod 2 v_max) − v_max     (Nyquist: v' in [−v_max, v_max))
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace rvio::sensors {

/// v_R = R_RB (v_B + ω_B × p_BR_B): velocity of the radar origin in R, from the body's linear
/// velocity v_B and angular velocity ω_B (both in B) and the lever arm p_BR_B.
inline Eigen::Vector3d radarVelocity_R(const Eigen::Quaterniond& q_BR, const Eigen::Vector3d& p_BR_B,
                                       const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B) {
  return q_BR.conjugate() * (v_B + w_B.cross(p_BR_B));
}

/// v_r = −μᵀ (v_R − v_target_R).
inline double radialSpeed(const Eigen::Vector3d& mu_R, const Eigen::Vector3d& v_R,
                          const Eigen::Vector3d& v_target_R = Eigen::Vector3d::Zero()) {
  return -mu_R.dot(v_R - v_target_R);
}

/// ((v + v_max) mod 2 v_max) − v_max, with a non-negative modulo: the result is in [−v_max, v_max).
inline double wrapDoppler(double v, double v_max) {
  const double span = 2.0 * v_max;
  double m = std::fmod(v + v_max, span);
  if (m < 0.0) m += span;
  return m - v_max;
}

/// Index of the bin of width `resolution` centred on `x` (bins centred on multiples of it).
inline long binIndex(double x, double resolution) { return std::lround(x / resolution); }

inline double azimuth(const Eigen::Vector3d& mu) { return std::atan2(mu.y(), mu.x()); }
inline double elevation(const Eigen::Vector3d& mu) {
  return std::atan2(mu.z(), std::hypot(mu.x(), mu.y()));
}

/// The forward unit bearing with sine-space coordinates (u, w); requires u² + w² ≤ 1.
inline Eigen::Vector3d bearingFromSine(double u, double w) {
  return {std::sqrt(std::max(0.0, 1.0 - u * u - w * w)), u, w};
}

}  // namespace rvio::sensors
