// Every setting of the estimator with its documented default (ROVIO/RadVIO values unless said),
// and its validated YAML form (rvio::config). An absent key keeps its default; an unknown key,
// a wrong type or an out-of-range value is an error naming file:line:col.
//
//   max_features: 25                 # feature slots N
//   estimate_camera_extrinsics: false
//   camera:        {width: 720, height: 540, fx: 360, fy: 360, cx: 359.5, cy: 269.5,
//                   q_BC_xyzw: [qx, qy, qz, qw], p_BC_B: [x, y, z]}
//   process_noise: {preset: vn100|rovio, pos, vel, att, acc_bias, gyr_bias, cam_pos, cam_att,
//                   radar_pos, radar_att, bearing, inv_distance}   # PSDs, unit²/s
//   initial_covariance: {pos, vel, att, yaw, acc_bias, gyr_bias, cam_pos, cam_att, radar_pos, radar_att}
//   vision:        {enabled, pyramid_levels, patch_size, min_level, max_level, ...}  (VisionConfig)
//   health:        {max_speed_mps, max_position_m, max_covariance}
//   imu_only_step_s: 0.1, max_measurement_latency_s: 0.5
// Docs: docs/estimator.md.
#pragma once

#include <string>

#include "rvio/config/yaml_config.h"
#include "rvio/estimator/filter.h"

namespace rvio::estimator {

struct VisionConfig {
  bool enabled = true;            ///< false: images are counted and ignored (the `rio` mode)
  int pyramid_levels = 4;         ///< ROVIO nLevels
  int patch_size = 6;             ///< fixed by the vision library (vision::kPatchSize)
  int min_level = 1;              ///< finest level used by the update (ROVIO endLevel)
  int max_level = 2;              ///< coarsest level used by the update (ROVIO startLevel)
  double intensity_noise = 400.0; ///< variance of the 2-D innovation, intensity² (σ = 20)
  double chi2_threshold = 9.21;   ///< 99 % for 2 DoF
  int iekf_max_iterations = 20;
  double iekf_stop_norm = 1e-4;
  bool use_huber = true;
  double huber_threshold = 10.0;  ///< intensity
  double min_gain = 0.5;          ///< brightness gain clamp
  double patch_rejection = 50.0;  ///< RMS intensity after mean removal at the updated pixel
  bool discriminativeness = true;
  double discriminativeness_step = 0.02;  ///< tangent step of the 4 probes, rad
  double discriminativeness_ratio = 1.1;
  bool patch_warping = true;           ///< sample patches through the propagated affine warp
  double align_seed_sigma_px = 10.0;  ///< alignConvergencePixelRange: multi-seed above this 2σ
  // Detection.
  int fast_threshold = 5;
  double min_score = 5.0;
  int num_buckets = 100;
  double bucket_radius_px = 100.0;
  double detect_below_fraction = 0.8;  ///< detect when fewer than this × N slots are in use
  double border_px = 8.0;              ///< features closer to the border are not in frame
  // Statistics and removal.
  double tracking_upper = 0.9;
  double tracking_lower = 0.8;
  double min_good_fraction = 0.75;  ///< below: bounds relaxed by 1.1, 1.21, ...
  // Patch refresh.
  double refresh_interval_s = 1.0;
  double refresh_min_score = 5.0;
  double refresh_score_ratio = 0.75;
  // Initialisation of new features.
  /// Fallback d when no median is available: 10 m (ρ = 0.1) with Var(ρ) = 4 ρ² (σ_ρ = 0.2, so
  /// the 2σ range is d ≥ 1.7 m). ROVIO's handheld 2 m with 0.5 ρ² (σ_ρ = 0.35) puts the flying
  /// scenes' 5–30 m features 1–1.5σ too close with an overconfident prior
  /// (docs/results/2026-12-15-feature-init-distance.md).
  double init_distance_m = 10.0;
  double init_bearing_var = 1e-5;       ///< rad² per tangent axis
  double init_inv_distance_var_factor = 4.0;  ///< Var(ρ) = factor · ρ²
  double median_max_relative_sigma = 0.3;     ///< features with σ_d/d below join the median
  int median_min_features = 4;                ///< more than 3 such features needed
  double min_inv_distance = 1e-6;             ///< ρ is clamped above this (d ≤ 10⁶ m)
};

struct HealthConfig {
  double max_speed_mps = 100.0;     ///< |v_B| above: diverged
  double max_position_m = 1e6;      ///< |p| above: diverged
  double max_covariance = 1e8;      ///< a diagonal entry above: diverged
};

struct EstimatorConfig {
  FilterConfig filter;                 ///< max_features, extrinsics, noise, initial covariance
  PinholeIntrinsics camera;            ///< intrinsics of the (single) camera
  VisionConfig vision;
  HealthConfig health;
  double imu_only_step_s = 0.1;        ///< with no measurement pending, propagate in such steps
  /// ... lagging the newest IMU sample by this much: images and scans may arrive up to this late
  /// relative to the IMU stream (older ones are rejected as late).
  double max_measurement_latency_s = 0.5;

  /// Throws std::invalid_argument with every problem when values are inconsistent.
  void validate() const;
};

/// Reads an estimator configuration map into `out` (keeps defaults for absent keys); issues go
/// to the reader's diagnostics. `r.finish()` is called.
void readEstimatorConfig(config::MapReader& r, EstimatorConfig& out);
/// Loads and validates a YAML file; throws config::ConfigError listing every problem.
EstimatorConfig loadEstimatorConfig(const std::string& path);
/// The same from YAML text (tests, embedded configurations).
EstimatorConfig parseEstimatorConfig(const std::string& yaml_text, const std::string& name);

}  // namespace rvio::estimator
