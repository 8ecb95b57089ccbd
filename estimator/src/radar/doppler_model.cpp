#include "rvio/estimator/radar/doppler_model.h"

#include <algorithm>
#include <cmath>

#include "rvio/estimator/math/so3.h"

namespace rvio::estimator::radar {

Eigen::Vector3d radarVelocity(const DopplerModelInput& x) {
  const Eigen::Vector3d w = x.v_B + (x.omega_bar_B - x.b_g).cross(x.p_BR_B);
  return x.q_BR.conjugate() * w;
}

double predictRadialSpeed(const Eigen::Vector3d& mu_R,
                          const DopplerModelInput& x,
                          DopplerJacobians* jacobians) {
  const Eigen::Vector3d u = radarVelocity(x);
  if (jacobians != nullptr) {
    const Eigen::Matrix3d R_RB = x.q_BR.conjugate().toRotationMatrix();
    const Eigen::RowVector3d mu_R_RB = -mu_R.transpose() * R_RB;
    jacobians->d_v_B = mu_R_RB;
    jacobians->d_b_g = mu_R_RB * skew(x.p_BR_B);
    jacobians->d_p_BR_B = mu_R_RB * skew(x.omega_bar_B - x.b_g);
    jacobians->d_theta_BR = -mu_R.transpose() * skew(u);
  }
  return -mu_R.dot(u);
}

double azimuthRad(const Eigen::Vector3d& p_R) { return std::atan2(p_R.y(), p_R.x()); }

double elevationRad(const Eigen::Vector3d& p_R) {
  return std::atan2(p_R.z(), std::hypot(p_R.x(), p_R.y()));
}

bool RadarPointFilter::accepts(const RadarPoint& point) const {
  if (!point.p_R.allFinite() || !std::isfinite(point.v_r) || !std::isfinite(point.snr_db)) {
    return false;
  }
  const double range = point.p_R.norm();
  if (range < range_min_m || range > range_max_m) return false;
  if (std::abs(azimuthRad(point.p_R)) > azimuth_max_rad) return false;
  if (std::abs(elevationRad(point.p_R)) > elevation_max_rad) return false;
  return point.snr_db > snr_min_db;
}

}  // namespace rvio::estimator::radar
