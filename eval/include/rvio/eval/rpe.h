// Relative pose error, translation part, over path-distance segments (evo metrics.RPE with
// --delta D --delta_unit m, filters.filter_pairs_by_path).
//
//   Eᵢⱼ = (Qᵢ⁻¹Qⱼ)⁻¹(Pᵢ⁻¹Pⱼ),   error = ‖trans(Eᵢⱼ)‖ = ‖tᴾᵢⱼ − tᵠᵢⱼ‖,   tᵢⱼ = Rᵢᵀ(pⱼ − pᵢ)
//
// Any rigid alignment cancels, but an orientation error at a segment's start leaks into the
// translation error (1° over 10 m ≈ 17 cm).
//
// Pairs (i, j):
// - consecutive (evo default): walk the poses summing step lengths ‖pₖ − pₖ₋₁‖; every time the sum
//   reaches ≥ D record k and reset the sum to 0; pairs are successive recorded indices. The first
//   ~D metres before the first boundary and the trailing remainder are not covered. No tolerance.
// - all pairs (evo --all_pairs): for every i, the j > i whose cumulative distance dⱼ − dᵢ is
// nearest
//   to D (the first on a tie), kept if |dⱼ − dᵢ − D| ≤ D·delta_tolerance (±1 m for 10 m).
// The distances come from the estimate (evo default) or the reference (evo --pairs_from_reference).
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
