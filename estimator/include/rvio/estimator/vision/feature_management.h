// ROVIO's feature-management decisions as pure functions of per-slot facts (no filter state):
// which features to remove after an image update, when to refresh a patch, and the median
// inverse distance a new feature starts with.
#pragma once

#include <vector>

#include "rvio/estimator/vision/feature_statistics.h"

namespace rvio::estimator::vision {

/// One feature slot after the image update of a frame.
struct SlotState {
  const FeatureStatistics* statistics = nullptr;  ///< nullptr: free slot
  bool tracked_this_frame = false;
};

struct RemovalOptions {
  double upper = 0.9;               ///< trackingUpperBound
  double lower = 0.8;               ///< trackingLowerBound
  double min_good_fraction = 0.75;  ///< minTrackedAndFreeFeatures
  double removal_factor = 1.1;      ///< removalFactor
};

/// Indices of the slots to free, in ROVIO's order:
///  1. every feature with !isGood(upper, lower);
///  2. then, while free slots < min_good_fraction N - tracked (N = slots.size()), features not
///     tracked in this frame are removed when !isGood(upper f, lower f), passing over the slots
///     in order with f = removal_factor, removal_factor², ... (stricter bounds each pass), until
///     enough slots are free or no untracked feature is left.
std::vector<int> selectFeaturesToRemove(const std::vector<SlotState>& slots,
                                        const RemovalOptions& options = {});

struct RefreshOptions {
  double interval_s = 1.0;    ///< at most one refresh per this many seconds
  double min_score = 5.0;     ///< absolute score the new patch needs
  double score_ratio = 0.75;  ///< and this fraction of the old patch's score
};

/// ROVIO's patch refresh: a tracked feature whose patch is at least interval_s old gets the
/// patch extracted at its current estimate if that patch scores well enough.
bool shouldRefreshPatch(bool tracked,
                        double seconds_since_refresh,
                        double new_score,
                        double old_score,
                        const RefreshOptions& options = {});

/// A feature that may vote for the initial inverse distance of a new one.
struct DepthVote {
  double inverse_distance = 0.0;  ///< rho = 1/d, 1/m
  double relative_sigma = 0.0;    ///< sigma_d / d
  bool in_front = true;           ///< d > 0 along the bearing
};

struct DepthInitOptions {
  double fallback_inverse_distance = 0.1;  ///< 1 / init_distance_m (10 m, see EstimatorConfig)
  double max_relative_sigma = 0.3;         ///< votes need sigma_d / d below this
  int min_votes = 4;                       ///< more than 3 votes, else the fallback
};

/// Median of the inverse distances of the in-front, well-estimated votes (the mean of the two
/// middle ones for an even count), or the fallback if there are fewer than min_votes.
double initialInverseDistance(const std::vector<DepthVote>& votes,
                              const DepthInitOptions& options = {});

}  // namespace rvio::estimator::vision
