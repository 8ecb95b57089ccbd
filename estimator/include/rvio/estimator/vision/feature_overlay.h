// Drawing what the filter tracks on its camera image ("radvio ... --feature-images"): one
// colour-coded marker per feature, optional 2-sigma pixel ellipses, ids and a status line.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "rvio/estimator/vision/feature_statistics.h"

namespace rvio::estimator::vision {

/// One feature as the overlay shows it.
struct FeatureMarker {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< level-0 pixel (after the update)
  int id = -1;                                      ///< shown next to the marker if >= 0
  TrackStatus status = TrackStatus::kTracked;
  bool is_new = false;  ///< added in this frame (drawn as a square)
  /// 2x2 pixel covariance (px²) of the prediction; an all-zero matrix draws no ellipse.
  Eigen::Matrix2d pixel_covariance = Eigen::Matrix2d::Zero();
};

struct OverlayOptions {
  int marker_radius_px = 6;
  bool draw_ids = true;
  bool draw_ellipses = true;
  double ellipse_sigma = 2.0;
};

/// Colours (BGR): tracked green, failed alignment red, failed tracking (gated) orange, new
/// features blue squares; not-in-frame features are skipped. `caption` (e.g. time and counts)
/// is written in the top-left corner. Returns a CV_8UC3 image of the input's size. Throws
/// std::invalid_argument unless `gray` is a non-empty CV_8UC1 image; markers outside the image
/// or with non-finite values are skipped.
cv::Mat drawFeatureOverlay(const cv::Mat& gray,
                           const std::vector<FeatureMarker>& markers,
                           const std::string& caption = {},
                           const OverlayOptions& options = {});

}  // namespace rvio::estimator::vision
