#include "rvio/eval/rpe.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace rvio::eval {

IndexPairs pairsByPathDistance(const Trajectory& poses, const RpeOptions& options) {
  IndexPairs pairs;
  if (poses.size() < 2) return pairs;
  const double delta = options.delta_m;
  if (options.pairing == RpePairing::kAllPairs) {
    // cumulative distances first, then differences, as evo (same rounding)
    std::vector<double> d(poses.size(), 0.0);
    for (size_t k = 1; k < poses.size(); ++k) {
      d[k] = d[k - 1] + (poses[k].p_IB_I - poses[k - 1].p_IB_I).norm();
    }
    const double tol = delta * options.delta_tolerance;
    // d is non-decreasing, so |dⱼ − dᵢ − D| falls then rises with j: the nearest j is the first
    // with dⱼ − dᵢ ≥ D or the first index of the plateau just before it (evo's argmin: first on a
    // tie). Binary search keeps long trajectories O(n log n).
    const auto gap = [&](size_t i, size_t j) { return std::abs(d[j] - d[i] - delta); };
    for (size_t i = 0; i + 1 < poses.size(); ++i) {
      const auto first_at_least = std::partition_point(
          d.begin() + static_cast<std::ptrdiff_t>(i) + 1, d.end(), [&](double dj) {
            return dj - d[i] < delta;
          });
      const size_t above = static_cast<size_t>(first_at_least - d.begin());
      std::optional<size_t> best;
      if (above > i + 1) {
        // first index whose distance equals that of the last index below D
        const double below_d = d[above - 1];
        const auto plateau = std::lower_bound(d.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                                              d.begin() + static_cast<std::ptrdiff_t>(above),
                                              below_d);
        best = static_cast<size_t>(plateau - d.begin());
      }
      if (above < d.size() && (!best || gap(i, above) < gap(i, *best))) best = above;
      if (best && gap(i, *best) <= tol) pairs.emplace_back(i, *best);
    }
    return pairs;
  }
  std::vector<size_t> ids;
  double path = 0.0;
  for (size_t k = 1; k < poses.size(); ++k) {
    path += (poses[k].p_IB_I - poses[k - 1].p_IB_I).norm();
    if (path >= delta) {
      ids.push_back(k);
      path = 0.0;
    }
  }
  for (size_t n = 1; n < ids.size(); ++n) pairs.emplace_back(ids[n - 1], ids[n]);
  return pairs;
}

RpeResult rpeTranslation(const Trajectory& reference,
                         const Trajectory& estimate,
                         const RpeOptions& options) {
  if (reference.size() != estimate.size()) {
    throw std::invalid_argument("rpeTranslation: needs associated trajectories of equal size");
  }
  RpeResult r;
  r.pairs = pairsByPathDistance(
      options.distances_from == RpeDistancesFrom::kEstimate ? estimate : reference, options);
  r.errors.reserve(r.pairs.size());
  for (const auto& [i, j] : r.pairs) {
    const Eigen::Vector3d t_p =
        estimate[i].q_IB.conjugate() * (estimate[j].p_IB_I - estimate[i].p_IB_I);
    const Eigen::Vector3d t_q =
        reference[i].q_IB.conjugate() * (reference[j].p_IB_I - reference[i].p_IB_I);
    r.errors.push_back((t_p - t_q).norm());
  }
  return r;
}

}  // namespace rvio::eval
