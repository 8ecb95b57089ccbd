#include "rvio/estimator/vision/feature_management.h"

#include <algorithm>
#include <cmath>

namespace rvio::estimator::vision {

std::vector<int> selectFeaturesToRemove(const std::vector<SlotState>& slots,
                                        const RemovalOptions& options) {
  const int n = static_cast<int>(slots.size());
  std::vector<bool> removed(n, false);
  std::vector<int> out;
  int free_count = 0, tracked = 0;
  for (int i = 0; i < n; ++i) {
    const SlotState& s = slots[i];
    if (!s.statistics) {
      ++free_count;
      continue;
    }
    if (s.tracked_this_frame) ++tracked;
    if (!s.statistics->isGood(options.upper, options.lower)) {
      removed[i] = true;
      out.push_back(i);
      ++free_count;
    }
  }
  const double required_free = options.min_good_fraction * n - tracked;
  double factor = options.removal_factor;
  while (free_count < required_free) {
    bool any_candidate = false;
    for (int i = 0; i < n && free_count < required_free; ++i) {
      const SlotState& s = slots[i];
      if (!s.statistics || removed[i] || s.tracked_this_frame) continue;
      any_candidate = true;
      if (!s.statistics->isGood(options.upper * factor, options.lower * factor)) {
        removed[i] = true;
        out.push_back(i);
        ++free_count;
      }
    }
    if (!any_candidate || !(factor < 1e6)) break;
    factor *= options.removal_factor;
  }
  return out;
}

bool shouldRefreshPatch(bool tracked,
                        double seconds_since_refresh,
                        double new_score,
                        double old_score,
                        const RefreshOptions& options) {
  return tracked && seconds_since_refresh >= options.interval_s && new_score >= options.min_score &&
         new_score >= options.score_ratio * old_score;
}

double initialInverseDistance(const std::vector<DepthVote>& votes,
                              const DepthInitOptions& options) {
  std::vector<double> rho;
  for (const DepthVote& v : votes) {
    if (v.in_front && std::isfinite(v.inverse_distance) && v.inverse_distance > 0.0 &&
        v.relative_sigma < options.max_relative_sigma) {
      rho.push_back(v.inverse_distance);
    }
  }
  if (static_cast<int>(rho.size()) < options.min_votes || rho.empty()) {
    return options.fallback_inverse_distance;
  }
  std::sort(rho.begin(), rho.end());
  const size_t m = rho.size() / 2;
  return rho.size() % 2 ? rho[m] : 0.5 * (rho[m - 1] + rho[m]);
}

}  // namespace rvio::estimator::vision
