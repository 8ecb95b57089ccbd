// Relative pose error, translation part, over path-distance segments (evo metrics.RPE with
// --delta D --delta_unit m, filters.filter_pairs_by_path).
//
//   Eᵢⱼ = (Qᵢ⁻¹Qⱼ)⁻¹(Pᵢ⁻¹Pⱼ),   error = ‖trans(Eᵢⱼ)‖ = ‖tᴾᵢⱼ − tᵠᵢⱼ‖,   tᵢⱼ = Rᵢᵀ(pⱼ − pᵢ)
//
// Any rigid alignment cancels, but an orientation error at a segment's start leaks into the
// translation error (1° over 10 m ≈ 17 cm).
//
// Pairs (i, j), evo's filters.filter_pairs_by_path on the poses given (metrics.RPE: the estimate
// unless --pairs_from_reference; tolerance tol = D·delta_tolerance, evo --delta_tol default 0.1):
// - consecutive (evo default): walk the poses summing step lengths ‖pₖ − pₖ₋₁‖; every time the sum
//   reaches ≥ D record k and reset the sum to 0; pairs are successive recorded indices. The first
//   ~D metres before the first boundary and the trailing remainder are not covered. No tolerance.
// - all pairs (evo --all_pairs): with cumulative distances dₖ = Σ_{m≤k}‖pₘ − pₘ₋₁‖, for every i
//   the j > i minimising |dⱼ − dᵢ − D| (the first on a tie, numpy argmin), kept if that minimum is
//   ≤ tol (±1 m for 10 m).
// Distances come from the estimate (kEstimate, evo's default for both variants, what metrics.json
// reports) or the reference (kReference, evo --pairs_from_reference).
#pragma once

#include <utility>
#include <vector>

#include "rvio/eval/trajectory.h"

namespace rvio::eval {

enum class RpePairing { kConsecutive, kAllPairs };
enum class RpeDistancesFrom { kEstimate, kReference };

struct RpeOptions {
  double delta_m = 10.0;
  double delta_tolerance = 0.1;  ///< evo --delta_tol (relative; used by all-pairs only)
  RpePairing pairing = RpePairing::kConsecutive;
  RpeDistancesFrom distances_from = RpeDistancesFrom::kEstimate;
};

using IndexPairs = std::vector<std::pair<size_t, size_t>>;

/// Index pairs of `poses` by path distance (see the header comment).
IndexPairs pairsByPathDistance(const Trajectory& poses, const RpeOptions& options);

struct RpeResult {
  IndexPairs pairs;
  std::vector<double> errors;  ///< one per pair, metres
};

/// RPE translation errors of an associated estimate (same size as the reference).
RpeResult rpeTranslation(const Trajectory& reference,
                         const Trajectory& estimate,
                         const RpeOptions& options);

}  // namespace rvio::eval
