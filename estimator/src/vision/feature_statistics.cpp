#include "rvio/estimator/vision/feature_statistics.h"

#include <algorithm>

namespace rvio::estimator::vision {

void FeatureStatistics::record(TrackStatus status) {
  last_ = status;
  ++total_;
  const bool in_frame = status != TrackStatus::kNotInFrame;
  const double av = 1.0 / options_.local_visibility_range;
  local_visibility_ = (1.0 - av) * local_visibility_ + (in_frame ? av : 0.0);
  if (!in_frame) return;
  const bool tracked = status == TrackStatus::kTracked;
  if (tracked) ++tracked_;
  const double aq = 1.0 / options_.local_quality_range;
  local_quality_ = (1.0 - aq) * local_quality_ + (tracked ? aq : 0.0);
}

double FeatureStatistics::globalQuality() const {
  if (total_ == 0) return 0.0;
  const double ratio = static_cast<double>(tracked_) / total_;
  return ratio * std::min(total_ / options_.local_visibility_range, 1.0);
}

bool FeatureStatistics::isGood(double upper, double lower) const {
  return local_quality_ * local_visibility_ > upper - (upper - lower) * globalQuality();
}

}  // namespace rvio::estimator::vision
