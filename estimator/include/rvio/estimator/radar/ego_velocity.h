// Radar ego-velocity from one scan, REVE-style: the loosely coupled front end of the rrxio
// configuration (estimator-notes §3). Every valid point i gives one linear equation in the radar
// velocity v_R:   mu_i^T v_R = -v_r,i    (conventions.h: v_r = -mu^T v_R).
//
// Pipeline: pre-filter -> zero-velocity test -> RANSAC over 3-point least-squares solutions ->
// least-squares refit on the inliers with a condition check and the covariance
//   P = e^T e / (n - 3) (H^T H)^-1 + diag(offset²)
// -> σ rejection -> optional orthogonal distance regression (ODR) when there are more than
// `odr_min_inliers` inliers and |v_R| > `odr_min_speed_mps`.
//
// ODR model: the bearings are noisy too, mu_i = mu~_i + δ_i with per-component σ_x,ij and
// y_i = -v_r,i with σ_y. Minimising Σ (y_i - (mu~_i + δ_i)^T v)² / σ_y² + Σ_j δ_ij² / σ_x,ij²
// over v and every δ_i is, for this linear model, the same as minimising over v alone
//   Σ (y_i - mu~_i^T v)² / s_i(v),    s_i(v) = σ_y² + v^T diag(σ_x,i²) v,
// with the optimal correction δ_i = diag(σ_x,i²) v (y_i - mu~_i^T v) / s_i. We solve it by
// Gauss-Newton on the weighted residuals; the covariance is the residual variance times
// (J^T J)^-1 (ODRPACK's scaling) plus the offsets.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "rvio/estimator/radar/doppler_model.h"
#include "rvio/core/messages.h"

namespace rvio::estimator::radar {

/// Settings; the defaults are RRxIO's (REVE demo values in comments). Axes are this project's
/// radar frame (x boresight, y left, z up); REVE's TI frame has its boresight on y, so its
/// offsets (0.1, 0.05, 0.1) become (0.05, 0.1, 0.1) here.
struct EgoVelocityConfig {
  RadarPointFilter filter{0.25, 100.0, 60.0 * M_PI / 180.0, 60.0 * M_PI / 180.0, 5.0};
  // zero-velocity test
  double zero_velocity_threshold_mps = 0.05;  ///< on the (1 - outlier share) quantile of |v_r|
  double allowed_outlier_share = 0.25;
  double zero_velocity_sigma_mps = 0.025;
  // RANSAC
  double outlier_probability = 0.4;       ///< p_o
  double success_probability = 0.999999;  ///< p_s (REVE demo 0.9999)
  double inlier_threshold_mps = 0.25;     ///< |residual| bound (REVE demo 0.15)
  uint64_t seed = 1;  ///< with the scan stamp, seeds the sample draws (same input, same result)
  // refit
  double max_condition_number = 1e3;                 ///< cond(H^T H)
  Eigen::Vector3d sigma_offset_mps{0.05, 0.1, 0.1};  ///< added to the σ (REVE demo 0.025/0.05/0.05)
  Eigen::Vector3d max_sigma_mps{0.5, 0.5, 0.5};      ///< reject above (REVE demo 0.2/0.15/0.2)
  // ODR
  bool use_odr = true;
  int odr_min_inliers = 10;        ///< ODR needs MORE inliers than this
  double odr_min_speed_mps = 1.5;  ///< REVE demo 4.0
  double odr_sigma_v_r_mps = 0.125;
  double odr_sigma_bearing_base_rad = 2.0 * M_PI / 180.0;  ///< σ_x = base + scale (1 - |mu_j|)
  double odr_sigma_bearing_scale_rad = 10.0 * M_PI / 180.0;
  int odr_max_iterations = 20;

  /// RANSAC iterations: floor(log(1 - p_s) / log(1 - (1 - p_o)^3)) (56 here, 37 for REVE demo).
  int ransacIterations() const;
};

enum class EgoVelocityStatus {
  kOk,
  kZeroVelocity,    ///< stationary: v_R = 0 with the zero-velocity σ
  kTooFewPoints,    ///< fewer than 3 valid points, or fewer than 4 inliers (no covariance)
  kIllConditioned,  ///< cond(H^T H) above the limit
  kSigmaTooLarge,   ///< some σ above max_sigma
};

std::string toString(EgoVelocityStatus status);

struct EgoVelocityEstimate {
  EgoVelocityStatus status = EgoVelocityStatus::kTooFewPoints;
  Eigen::Vector3d v_R = Eigen::Vector3d::Zero();  ///< radar velocity in R
  Eigen::Matrix3d P_R = Eigen::Matrix3d::Zero();  ///< its covariance
  int valid_points = 0;
  std::vector<int> inliers;  ///< indices into scan.points
  bool odr_used = false;
  double condition_number = 0.0;

  /// A usable measurement (a velocity or a zero-velocity detection).
  bool usable() const {
    return status == EgoVelocityStatus::kOk || status == EgoVelocityStatus::kZeroVelocity;
  }
};

/// Estimates the radar's velocity from one scan.
EgoVelocityEstimate estimateEgoVelocity(const RadarScan& scan, const EgoVelocityConfig& config);

/// A body velocity and covariance.
struct BodyVelocity {
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();
  Eigen::Matrix3d P_B = Eigen::Matrix3d::Zero();
};

/// v_B = R_BR v_R - omega_B x p_BR_B,  P_B = R_BR P_R R_BR^T (omega bias-corrected).
BodyVelocity bodyVelocityFromRadar(const Eigen::Vector3d& v_R,
                                   const Eigen::Matrix3d& P_R,
                                   const Eigen::Quaterniond& q_BR,
                                   const Eigen::Vector3d& p_BR_B,
                                   const Eigen::Vector3d& omega_B);

}  // namespace rvio::estimator::radar
