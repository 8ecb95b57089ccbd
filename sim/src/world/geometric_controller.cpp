#include <cmath>

#include "rvio/core/conventions.h"
#include "rvio/sim/world/controller.h"

namespace rvio::sim {

namespace {
Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return Eigen::Vector3d(S(2, 1), S(0, 2), S(1, 0)); }
}  // namespace

GeometricController::GeometricController(const QuadrotorParams& params,
                                         const ControllerGains& gains)
    : params_(params), mixer_(params) {
  const double wp = gains.position_natural_frequency, wr = gains.attitude_natural_frequency;
  const double z = gains.damping_ratio;
  k_p_ = Eigen::Vector3d::Constant(params.mass_kg * wp * wp);
  k_v_ = Eigen::Vector3d::Constant(2 * z * params.mass_kg * wp);
  k_R_ = params.inertia_kgm2 * wr * wr;
  k_w_ = params.inertia_kgm2 * 2 * z * wr;
}

ControlOutput GeometricController::compute(const BodyTruth& x, const TrajectoryPoint& d) const {
  const double m = params_.mass_kg;
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d R = x.q_IB.toRotationMatrix();

  // translational loop: the desired force, never pointing downwards
  const Eigen::Vector3d e_p = x.p_IB_I - d.p_I, e_v = x.v_I - d.v_I;
  Eigen::Vector3d F = -k_p_.cwiseProduct(e_p) - k_v_.cwiseProduct(e_v) + m * (d.a_I + kGravity * e3);
  if (F.z() < 0.1 * m * kGravity) F.z() = 0.1 * m * kGravity;
  const double F_norm = F.norm();

  // desired attitude from the force direction and the yaw
  const Eigen::Vector3d b3 = F / F_norm;
  const Eigen::Vector3d b1c(std::cos(d.yaw), std::sin(d.yaw), 0.0);
  Eigen::Vector3d b2 = b3.cross(b1c);
  if (b2.norm() < 1e-6) b2 = b3.cross(R.col(0));  // thrust along the yaw axis: keep the heading
  b2.normalize();
  const Eigen::Vector3d b1 = b2.cross(b3);
  Eigen::Matrix3d R_d;
  R_d << b1, b2, b3;

  // desired body rate from the jerk (differential flatness), in the desired frame
  const Eigen::Vector3d h = (m / F_norm) * (d.j_I - b3.dot(d.j_I) * b3);
  const Eigen::Vector3d w_d(-h.dot(b2), h.dot(b1), d.yaw_rate * b3.dot(e3));

  // rotational loop
  const Eigen::Matrix3d R_tRd = R.transpose() * R_d;
  const Eigen::Vector3d e_R = 0.5 * vee(R_tRd.transpose() - R_tRd);  // R_dᵀR − RᵀR_d
  const Eigen::Vector3d w_d_B = R_tRd * w_d;
  const Eigen::Vector3d e_w = x.omega_B - w_d_B;
  const Eigen::Vector3d J = params_.inertia_kgm2;
  const Eigen::Vector3d Jw = J.cwiseProduct(x.omega_B);
  const Eigen::Vector3d M = -k_R_.cwiseProduct(e_R) - k_w_.cwiseProduct(e_w) + x.omega_B.cross(Jw) -
                            J.cwiseProduct(x.omega_B.cross(w_d_B));

  ControlOutput out;
  out.collective_n = std::max(0.0, F.dot(R.col(2)));
  out.moment_B = M;
  out.thrusts_n = mixer_.thrusts(out.collective_n, M, &out.saturated);
  return out;
}

}  // namespace rvio::sim
