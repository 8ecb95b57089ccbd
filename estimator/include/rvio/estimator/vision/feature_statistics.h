// Per-feature tracking statistics and ROVIO's keep/remove rule.
#pragma once

namespace rvio::estimator::vision {

/// Outcome of one image update for one feature.
enum class TrackStatus {
  kTracked,          ///< update accepted
  kFailedAlignment,  ///< no convergence, ambiguous seeds, patch error or discriminativeness
  kFailedTracking,   ///< gated out (chi^2) or otherwise rejected
  kNotInFrame,       ///< predicted outside the image: affects visibility, not quality
};

struct StatisticsOptions {
  double local_quality_range = 10.0;      ///< EMA length (frames) of tracked vs failed
  double local_visibility_range = 100.0;  ///< EMA length (frames) of in-frame vs not
};

/// Tracking history of one feature since it was added.
///   local quality  q <- (1 - 1/Lq) q + [tracked]/Lq     on frames where it was in frame
///   visibility     v <- (1 - 1/Lv) v + [in frame]/Lv     on every frame
///   global quality g = tracked / total x min(total / Lv, 1)
/// All start at q = v = 1, counts 0. The feature is good while  q v > upper - (upper - lower) g,
/// so a new feature goes at its first failure and an established one (g ~ 1) tolerates a few.
class FeatureStatistics {
 public:
  explicit FeatureStatistics(const StatisticsOptions& options = {}) : options_(options) {}

  void record(TrackStatus status);

  double localQuality() const { return local_quality_; }
  double localVisibility() const { return local_visibility_; }
  double globalQuality() const;
  int trackedCount() const { return tracked_; }
  int totalCount() const { return total_; }
  TrackStatus lastStatus() const { return last_; }

  /// ROVIO's isGoodFeature with trackingUpperBound / trackingLowerBound (config 0.9 / 0.8). The
  /// removal (feature_management.h) scales both by 1.1, 1.21, ... (stricter) for untracked
  /// features when too few slots are tracked or free.
  bool isGood(double upper = 0.9, double lower = 0.8) const;

 private:
  StatisticsOptions options_;
  double local_quality_ = 1.0;
  double local_visibility_ = 1.0;
  int tracked_ = 0;
  int total_ = 0;
  TrackStatus last_ = TrackStatus::kTracked;
};

}  // namespace rvio::estimator::vision
