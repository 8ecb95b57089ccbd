// The radial-speed (Doppler) measurement model of one radar point, its Jacobians and the
// per-point pre-filter (paper §III "Radial Speed Measurement Update").
//
// Model (conventions.h: v_r = -mu^T v_R):
//   v_R = R_RB (v_B + (omega_bar - b_g) x p_BR_B)        radar velocity in R
//   h   = -mu^T v_R
// with v_B the true body velocity v_IB_B, omega_bar the raw gyro at mid-chirp, b_g the gyro bias,
// p_BR_B the lever arm (radar origin relative to the body, in B) and R_RB = R(q_BR)^T.
//
// Jacobians, in this project's perturbation convention: vectors additive, the radar rotation on
// the RIGHT (radar side), q_BR = q̂_BR ⊗ Exp(δθ_R). With w = v_B + (omega_bar - b_g) x p_BR_B and
// u = R_RB w:
//   ∂h/∂v_B    = -mu^T R_RB
//   ∂h/∂b_g    = -mu^T R_RB [p_BR_B]x
//   ∂h/∂p_BR_B = -mu^T R_RB [omega_bar - b_g]x
//   ∂h/∂δθ_R   = -mu^T [u]x
// (The paper's ∂h/∂q = +mu^T [u]x is the same block for a perturbation of the opposite side/sign;
//  the velocity block of the released code has the opposite sign because its state is -v_B.)
// No other state enters h; gyro and bearing noise are neglected, as in the paper.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "rvio/core/messages.h"

namespace rvio::estimator::radar {

/// The four non-zero Jacobian blocks of h.
struct DopplerJacobians {
  Eigen::RowVector3d d_v_B;       ///< w.r.t. the body velocity v_IB_B
  Eigen::RowVector3d d_b_g;       ///< w.r.t. the gyro bias
  Eigen::RowVector3d d_p_BR_B;    ///< w.r.t. the radar lever arm
  Eigen::RowVector3d d_theta_BR;  ///< w.r.t. δθ_R of q_BR = q̂_BR ⊗ Exp(δθ_R)
};

/// The quantities h depends on.
struct DopplerModelInput {
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();          ///< body velocity v_IB_B, m/s
  Eigen::Vector3d b_g = Eigen::Vector3d::Zero();          ///< gyro bias, rad/s
  Eigen::Vector3d omega_bar_B = Eigen::Vector3d::Zero();  ///< raw gyro at mid-chirp, rad/s
  Eigen::Vector3d p_BR_B = Eigen::Vector3d::Zero();       ///< radar lever arm, m
  Eigen::Quaterniond q_BR = Eigen::Quaterniond::Identity();
};

/// Velocity of the radar origin in R: R_RB (v_B + (omega_bar - b_g) x p_BR_B).
Eigen::Vector3d radarVelocity(const DopplerModelInput& x);

/// Predicted radial speed h = -mu_R^T v_R of a static target with unit bearing mu_R; fills the
/// Jacobian blocks when `jacobians` is given.
double predictRadialSpeed(const Eigen::Vector3d& mu_R,
                          const DopplerModelInput& x,
                          DopplerJacobians* jacobians = nullptr);

/// Per-point acceptance of a radar detection. Angles in RADIANS (the released RadVIO compares
/// radians with degree limits, so its angular filter never rejects; this one does).
struct RadarPointFilter {
  double range_min_m = 0.1;
  double range_max_m = 1e9;
  double azimuth_max_rad = 60.0 * M_PI / 180.0;    ///< |atan2(y, x)| limit
  double elevation_max_rad = 60.0 * M_PI / 180.0;  ///< |atan2(z, hypot(x, y))| limit
  double snr_min_db = -1e9;                        ///< RadVIO has no SNR filter; REVE uses 5 dB

  /// True when the point is finite and inside every limit.
  bool accepts(const RadarPoint& point) const;
};

/// Azimuth atan2(y, x) and elevation atan2(z, hypot(x, y)) of a point in R (boresight +x).
double azimuthRad(const Eigen::Vector3d& p_R);
double elevationRad(const Eigen::Vector3d& p_R);

}  // namespace rvio::estimator::radar
