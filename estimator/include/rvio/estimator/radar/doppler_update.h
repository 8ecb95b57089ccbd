// The tightly coupled radar update: one scalar iterated-EKF update per radar point (paper §III),
// processed sequentially in cloud order, each gated against the state the previous points left.
//
//   residual  r(x) = h(x) − ṽ_r,  h = −μᵀ R_RB (v_B + (ω̄ − b_g) × p_BR_B)   (doppler_model.h)
//   H         non-zero only on δv_B, δb_g and, when the radar block is in the state,
//             δp_BR_B, δθ_BR (state_layout.h)
//   noise     R = noise_variance (0.002 m²/s², σ ≈ 0.045 m/s, the TI IWR6843 value)
//   gate      ν² / S > chi2_gate (6.63, χ² 1 DoF at 99 %) rejects the point
//   iterate   e_{i+1} = K_i (H_i e_i − r(x̂ ⊞ e_i)) until |e_{i+1} − e_i| < stop_norm (≤ 10 times)
//
// The iteration is the same as update/iekf_update.h but exploits the sparsity of H: only the
// 12 entries h depends on are re-linearised, P Hᵀ is a gather of 12 columns and P⁺ = P − K S Kᵀ
// a rank-1 downdate. Those 12 entries take each point's correction at once (the next point is
// linearised there); every other entry (position, attitude, features: h does not depend on them)
// and the covariance reset (Jr of the rotation corrections) take the scan's summed correction
// once, which agrees with per-point application to first order in the (small) corrections.
//
// Gate lock-out recovery (our addition, switchable): a per-point gate cannot tell "this point is
// an outlier" from "the state is wrong" (e.g. a radar rotation prior 80° off with a confident
// covariance). Then every point is gated, the filter runs on the IMU alone and diverges. So when
// more than `recovery_gated_share` of the valid points fail the gate against the scan's prior
// AND the REVE ego-velocity of the scan is well conditioned with more than that share of the
// valid points as inliers (the scan agrees with itself, so the state is what is wrong), those
// inliers are fused without the gate. gate_recovery = false is the paper's plain gate.
// Aliasing guard: "the scan agrees with itself" is no evidence when the scan may be aliased. Radial
// speeds beyond the radar's Doppler limit ±v_max wrap by 2 v_max (3.995 m/s for the IWR6843), and
// the wrapped speeds of a sparse scan in a narrow cone fit one wrong ego-velocity well (at 11 m/s
// in the field every point is wrapped). No point's radial speed exceeds the radar's speed |v_R|,
// so the recovery runs only when the state bounds it below the limit:
//   |v̂_R| + √chi2_gate σ ≤ max_unambiguous_speed_mps,  σ² = uᵀ P_vv u,  u = v̂_B,R / |v̂_B,R|
// with v̂_R = R_RB (v_B + (ω̄ − b_g) × p_BR_B) the state's radar velocity (u its direction in B).
// Above it the plain gate decides, as in the paper.
#pragma once

#include <vector>

#include "rvio/estimator/radar/doppler_model.h"
#include "rvio/estimator/radar/ego_velocity.h"
#include "rvio/estimator/state/filter_state.h"

namespace rvio::estimator::radar {

struct DopplerUpdateConfig {
  double noise_variance = 0.002;  ///< m²/s² (0.02 for a Zadar radar)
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
  std::vector<int> inliers;     ///< indices of the accepted points, in cloud order
};

/// Residual r = h(x) − v_r of one point and its Jacobian row (layout-sized) at state x. The
/// radar extrinsics come from the state when it has the radar block, else from `fixed_radar`.
double dopplerResidual(const FilterState& x,
                       const SensorExtrinsics& fixed_radar,
                       const Eigen::Vector3d& mu_R,
                       double v_r,
                       const Eigen::Vector3d& omega_bar_B,
                       Eigen::RowVectorXd* H = nullptr);

/// Runs the per-point updates of one scan on x (mean and covariance). omega_bar_B is the raw gyro
/// at mid-chirp; the state must already be propagated to that time.
DopplerScanStats updateDopplerScan(FilterState& x,
                                   const RadarScan& scan,
                                   const Eigen::Vector3d& omega_bar_B,
                                   const SensorExtrinsics& fixed_radar,
                                   const DopplerUpdateConfig& config);

}  // namespace rvio::estimator::radar
