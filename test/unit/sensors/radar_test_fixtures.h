// Shared fixtures of the radar tests: quiet parameters and analytic worlds.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "rvio/sensors/analytic_ray_caster.h"
#include "rvio/sensors/radar/radar_model.h"

namespace rvio::sensors::testing {

inline constexpr double kDeg = M_PI / 180.0;

/// Default parameters without random effects: no SNR fluctuation, no bearing noise.
inline RadarParams quietParams() {
  RadarParams p;
  p.snr_fluctuation_db = 0.0;
  p.bearing_noise_scale = 0.0;
  return p;
}

/// A square patch of side 2·half facing the origin, centred at `range` along (az, el).
inline AnalyticPlane patchFacingOrigin(double range, double az, double el, double half,
                                       double reflectivity = 1.0) {
  const Eigen::Vector3d mu(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  AnalyticPlane p;
  p.point_I = range * mu;
  p.normal_I = -mu;
  p.axis_u_I = Eigen::Vector3d::UnitZ().cross(mu);
  p.half_u = half;
  p.half_v = half;
  p.reflectivity = reflectivity;
  return p;
}

/// Unit bearing of a reported point.
inline Eigen::Vector3d bearingOf(const RadarPoint& p) { return p.p_R.normalized(); }

}  // namespace rvio::sensors::testing
