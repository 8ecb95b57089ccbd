// The generic iterated-EKF update on the filter state: any measurement (image patch, radar
// Doppler point, ...) supplies a function giving its residual and Jacobian at a linearisation
// point; this file does the iteration, gating, covariance update and reset.
//
//   residual r(x) = h(x) − z (m-vector), H = ∂r/∂δx at x (m × dim, error-state layout)
//   iterate  e_i = x_i ⊟ x̂,  S = H P Hᵀ + R,  K = P Hᵀ S⁻¹,  e_{i+1} = K (H e_i − r(x_i)),
//            x_{i+1} = x̂ ⊞ e_{i+1}   until |e_{i+1} − e_i| < stop_norm or max_iterations
//   gate     d² = νᵀ S⁻¹ ν with ν = r(x_i) − H e_i (the innovation w.r.t. the prior)
//   P⁺ = (I − K H) P (standard) or (I − K H) P (I − K H)ᵀ + K R Kᵀ (Joseph), then the reset
//   P⁺ ← J P⁺ Jᵀ with J = resetJacobian(x̂, e*) (state/filter_state.h).
// With max_iterations = 1 this is the plain EKF update.
#pragma once

#include <Eigen/Cholesky>
#include <functional>

#include "rvio/estimator/state/filter_state.h"

namespace rvio::estimator {

/// Fills the residual and Jacobian at `x`; returns false when the measurement cannot be
/// evaluated there (e.g. the feature left the image), which rejects the update.
using MeasurementFunction = std::function<bool(const FilterState& x, VecX& residual, MatX& H)>;

struct IekfOptions {
  int max_iterations = 20;       ///< 1 = EKF
  double stop_norm = 1e-4;       ///< on the change of the error-state step
  double chi2_threshold = 9.21;  ///< ≤ 0 disables gating (9.21: 99 % for 2 DoF; 6.63 for 1 DoF)
  bool joseph_form = false;
  bool reject_unconverged = true;  ///< reject when max_iterations pass without convergence
  /// First linearisation point x̂ ⊞ initial_delta (empty: the prior), e.g. a seed from a search.
  VecX initial_delta;
  /// A last check of the updated mean before anything is committed (e.g. the patch error at the
  /// new feature position); false rejects the update with kRejected.
  std::function<bool(const FilterState& updated)> accept;
  /// ≥ 0: `h` reads only this feature slot of the state it is given (e.g. a photometric row on
  /// one feature). The iterations then move only that slot of the linearisation point (the rest
  /// stays at the prior, where h does not look) and the full x̂ ⊞ e is formed once, at the end:
  /// the same result without a full-state ⊞ per iteration. −1: h may read anything.
  int measured_feature = -1;
  /// An accepted update gives `posterior` its mean only (P left empty) and keeps in
  /// UpdateResult::pending what finishCovariance needs: a search over several seeds then
  /// computes the covariance of the one it keeps, not of every accepted seed. Needs a posterior
  /// apart from the prior (std::invalid_argument otherwise).
  bool defer_covariance = false;
};

enum class UpdateStatus {
  kAccepted,
  kGated,         ///< Mahalanobis distance above the χ² threshold
  kInvalid,       ///< the measurement function refused the state
  kNotConverged,  ///< IEKF did not converge (and reject_unconverged)
  kNumericFailure, ///< non-finite residual/Jacobian or S not positive definite
  kRejected       ///< the accept check refused the updated state
};

const char* toString(UpdateStatus s);

/// The last linearisation of an accepted update: P Hᵀ, H and the factor of S = H P Hᵀ + R.
struct PendingCovariance {
  MatX pht;
  MatX H;
  Eigen::LLT<MatX> s_llt;
};

struct UpdateResult {
  UpdateStatus status = UpdateStatus::kInvalid;
  double mahalanobis2 = 0.0;  ///< d² of the last iteration
  int iterations = 0;
  VecX delta;  ///< e*: the accepted correction (error-state vector), empty if rejected
  PendingCovariance pending;  ///< filled for an accepted update with defer_covariance only
};

/// Updates `x` (mean and covariance) in place; `x` is untouched unless the result is accepted.
UpdateResult iekfUpdate(FilterState& x, const MatX& R, const MeasurementFunction& h,
                        const IekfOptions& options);
/// The same update of `prior` written to `posterior` (only if accepted; it may be `prior`): a
/// search over several seeds keeps its prior without copying it, covariance included, per seed.
UpdateResult iekfUpdate(const FilterState& prior, FilterState& posterior, const MatX& R,
                        const MeasurementFunction& h, const IekfOptions& options);

/// The covariance of a deferred accepted update `accepted` of `prior` (same R and joseph_form as
/// the update), written to `posterior`: what iekfUpdate would have given it (the same
/// expressions).
void finishCovariance(const FilterState& prior, const MatX& R, const UpdateResult& accepted,
                      const IekfOptions& options, FilterState& posterior);

/// P − K (P Hᵀ)ᵀ, the covariance after an update (before the reset). For m ≤ 2 measurement rows
/// (an image patch, a radar point) element by element, without packing the operands; equal to
/// `P - K * pht.transpose()` within rounding (tested at a tolerance, not bit for bit).
MatX covarianceAfterUpdate(const MatX& P, const MatX& K, const MatX& pht);

/// P ← J P Jᵀ with the block-diagonal reset Jacobian of a correction `delta` applied to `prior`.
void applyReset(const FilterState& prior, const VecX& delta, MatX& P);

}  // namespace rvio::estimator
