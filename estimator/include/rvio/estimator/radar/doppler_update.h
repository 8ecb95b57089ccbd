// The tightly coupled radar update: one scalar iterated-EKF update per radar point (paper §III),
// processed sequentially in cloud order, each gated against the state the previous points left.
// Docs: docs/estimator.md ("Radar fusion").
//
//   residual  r(x) = h(x) − ṽ_r,  h = −μᵀ R_RB (v_B + (ω̄ − b_g) × p_BR_B)   (doppler_model.h)
//   H         non-zero only on δv_B, δb_g and, when the radar block is in the state,
//             δp_BR_B, δθ_BR (state_layout.h)
//   noise     R = noise_variance (0.002 m²/s², σ ≈ 0.045 m/s, the TI IWR6843 value)
//             + σ_μ² |v̂_R − (μᵀv̂_R) μ|²     (bearing noise, our addition; 0 when the resolution is 0)
//             σ_μ² = sin²(angular_resolution) / (2 SNR)   (SNR linear, from the point's snr_db)
//             A bearing error δμ ⊥ μ moves h by −δμᵀ v_R: weak points weigh less where the radar
//             moves across the ray (v̂_R: the prior's radar velocity).
//   gate      ν² / S > chi2_gate (6.63, χ² 1 DoF at 99 %) rejects the point
//   iterate   e_{i+1} = K_i (H_i e_i − r(x̂ ⊞ e_i)) until |e_{i+1} − e_i| < stop_norm (≤ 10 times)
//
// Sparse: only the 12 entries h depends on are re-linearised and corrected per point (P Hᵀ is a
// gather of 12 columns, P⁺ = P − K S Kᵀ a rank-1 downdate); every other entry and the covariance
// reset take the scan's summed correction once (equal to per-point application to first order).
//
// Gate lock-out recovery (our addition, gate_recovery): when more than `recovery_gated_share` of
// the valid points fail the gate but the scan's REVE ego-velocity is well conditioned with more
// than that share as inliers, the state is what is wrong, and those inliers are fused ungated.
// Aliasing guard: wrapped radial speeds (beyond ±v_max) can fit one wrong ego-velocity, so the
// recovery runs only when the state bounds the radar speed below the limit:
//   |v̂_R| + √chi2_gate σ ≤ max_unambiguous_speed_mps,  σ² = uᵀ P_vv u,  u = v̂_B,R / |v̂_B,R|
// with v̂_R = R_RB (v_B + (ω̄ − b_g) × p_BR_B) the state's radar velocity (u its direction in B).
//
// Held extrinsics (hold_extrinsics, decided by extrinsics_excitation.h): their Jacobian blocks
// are zeroed and they are Schmidt "consider" states (K_c = 0), so a correlation left by earlier
// scans moves neither their mean nor their covariance block:
//   P⁺ = P − (k̃ kᵀ + k k̃ᵀ − k̃ k̃ᵀ) / s,  k = P Hᵀ, k̃ = k with the extrinsic rows zeroed.
// Zeroing the blocks, not only the gain, keeps the next image update from moving them through a
// correlation with the velocity.
#pragma once

#include <vector>

#include "rvio/estimator/radar/doppler_model.h"
#include "rvio/estimator/radar/ego_velocity.h"
#include "rvio/estimator/state/filter_state.h"

namespace rvio::estimator::radar {

struct DopplerUpdateConfig {
  double noise_variance = 0.002;  ///< m²/s² (0.02 for a Zadar radar)
  /// The radar's angular resolution, for the bearing-noise term of the header; 0: the bearing is
  /// exact (the paper's model).
  double angular_resolution_deg = 0.0;
  double chi2_gate = 6.63;        ///< ≤ 0 disables the gate
  int max_iterations = 10;
  double stop_norm = 1e-6;
  RadarPointFilter filter;  ///< range ≥ 0.1 m, |azimuth|, |elevation| ≤ 60°, no SNR limit
  bool gate_recovery = true;
  /// The radar's Doppler limit v_max (IWR6843: 3.995 m/s); ≤ 0: unknown, no aliasing guard.
  double max_unambiguous_speed_mps = 3.995;
  double recovery_gated_share = 0.5;
  int recovery_min_points = 6;
  EgoVelocityConfig recovery_ego_velocity;
};

/// What happened to the points of one scan.
struct DopplerScanStats {
  int points = 0;    ///< in the scan
  int filtered = 0;  ///< rejected by the pre-filter
  int accepted = 0;
  int gated = 0;                ///< rejected by the χ² gate
  int failed = 0;               ///< numeric failure (non-finite, S ≤ 0)
  bool gate_recovered = false;  ///< the lock-out recovery fused REVE inliers ungated
  bool extrinsics_held = false;  ///< hold_extrinsics was set and the state has the radar block
  std::vector<int> inliers;     ///< indices of the accepted points, in cloud order
};

/// The bearing-noise variance σ_μ² = sin²(res) / (2 SNR) of a point with SNR `snr_db` (0 when
/// the resolution is 0): its radial-speed variance is noise_variance + σ_μ² |v_⊥|².
double bearingNoiseVariance(const DopplerUpdateConfig& config, double snr_db);

/// The measurement variance of a point with bearing mu_R and SNR snr_db when the radar moves
/// with v_R (its frame): noise_variance + σ_μ² |v_R − (μᵀv_R) μ|².
double pointNoiseVariance(const DopplerUpdateConfig& config,
                          const Eigen::Vector3d& mu_R,
                          double snr_db,
                          const Eigen::Vector3d& v_R);

/// Residual r = h(x) − v_r of one point and its Jacobian row (layout-sized) at state x. The
/// radar extrinsics come from the state when it has the radar block, else from `fixed_radar`.
double dopplerResidual(const FilterState& x,
                       const SensorExtrinsics& fixed_radar,
                       const Eigen::Vector3d& mu_R,
                       double v_r,
                       const Eigen::Vector3d& omega_bar_B,
                       Eigen::RowVectorXd* H = nullptr);

/// Runs the per-point updates of one scan on x (mean and covariance). omega_bar_B is the raw gyro
/// at mid-chirp; the state must already be propagated to that time. hold_extrinsics: the radar
/// block of the state (if any) is held (header).
DopplerScanStats updateDopplerScan(FilterState& x,
                                   const RadarScan& scan,
                                   const Eigen::Vector3d& omega_bar_B,
                                   const SensorExtrinsics& fixed_radar,
                                   const DopplerUpdateConfig& config,
                                   bool hold_extrinsics = false);

}  // namespace rvio::estimator::radar
