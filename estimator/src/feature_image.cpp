#include "rvio/estimator/feature_image.h"

#include <cstdio>

namespace rvio::estimator {

std::vector<vision::FeatureMarker> featureMarkers(const EstimatorOutput& output,
                                                  const std::set<int64_t>& previous_ids) {
  std::vector<vision::FeatureMarker> markers;
  for (const FeatureOutput& f : output.features) {
    vision::FeatureMarker m;
    m.pixel = f.pixel;
    m.id = static_cast<int>(f.id);
    m.status = f.status;
    m.is_new = previous_ids.count(f.id) == 0;
    m.pixel_covariance = f.pixel_covariance;
    markers.push_back(m);
  }
  return markers;
}

std::string featureCaption(const EstimatorOutput& output, int new_features) {
  const Health& h = output.health;
  char buf[160];
  std::snprintf(buf, sizeof buf, "t %.2f s  tracked %d/%d  new %d  failed %d", nsToSeconds(output.t_ns),
                h.features_tracked, h.features_active, new_features,
                h.features_failed_alignment + h.features_failed_tracking);
  return buf;
}

cv::Mat FeatureImageDrawer::draw(const cv::Mat& gray, const EstimatorOutput& output) {
  const std::vector<vision::FeatureMarker> markers = featureMarkers(output, previous_ids_);
  int added = 0;
  previous_ids_.clear();
  for (const vision::FeatureMarker& m : markers) {
    added += m.is_new ? 1 : 0;
    previous_ids_.insert(m.id);
  }
  return vision::drawFeatureOverlay(gray, markers, featureCaption(output, added));
}

}  // namespace rvio::estimator
