// What the filter tracks, drawn on its camera image: the markers of an image output of the
// odometry (vision/feature_overlay.h) with each feature's 2σ pixel ellipse (FeatureOutput),
// new features (ids not in the previous image output) as squares, and a caption with the time
// and the counts. Used by `radvio run/replay --save-features`.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "rvio/estimator/odometry.h"
#include "rvio/estimator/vision/feature_overlay.h"

namespace rvio::estimator {

/// The overlay markers of an output's active features; `previous_ids` are the ids of the
/// previous image output (the others are new).
std::vector<vision::FeatureMarker> featureMarkers(const EstimatorOutput& output,
                                                  const std::set<int64_t>& previous_ids);

/// "t 12.35 s  tracked 14/20  new 3  failed 2" for an output.
std::string featureCaption(const EstimatorOutput& output, int new_features);

/// Draws a sequence of image outputs, remembering the ids between calls.
class FeatureImageDrawer {
 public:
  /// The overlay of `gray` (the image the output was computed from, CV_8UC1) for `output`.
  cv::Mat draw(const cv::Mat& gray, const EstimatorOutput& output);

 private:
  std::set<int64_t> previous_ids_;
};

}  // namespace rvio::estimator
