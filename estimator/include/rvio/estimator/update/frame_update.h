// The image update of one frame: every tracked feature is updated against the image (updateImage,
// image_update.h), then the feature set is managed (manageFeatures: removal, patch refresh, new
// features with their initial distance). Owns what persists between frames: the tracks, the
// camera model and the image pyramid. docs/estimator.md, "Vision front end".
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "rvio/core/messages.h"
#include "rvio/estimator/features/feature_manager.h"
#include "rvio/estimator/vision/image_pyramid.h"

namespace rvio::estimator {

/// Where the update takes an image's pyramid from instead of building its own: one pyramid (and
/// its FAST corners) per image shared by the estimators fed the same stream. Called with the image
/// being processed and vision.pyramid_levels. The result is used only if it has that many levels
/// and its level 0 is the image's own pixel buffer (else, or if null, the pyramid is built here),
/// so it must be that image's pyramid; the estimates are the same either way.
using PyramidSource =
    std::function<std::shared_ptr<const vision::ImagePyramid>(const Image& image, int levels)>;

struct FrameUpdateCounts {
  ImageUpdateCounts update;
  FeatureManagementCounts management;
};

class ImageFrameUpdate {
 public:
  ImageFrameUpdate(const PinholeIntrinsics& intrinsics, const VisionConfig& config,
                   int max_features);

  /// Updates x with `image` (x already propagated to its time). `depth` gives new features their
  /// initial distance (radvio: the radar voxel map); empty: the median of the active features.
  FrameUpdateCounts update(FilterState& x, const Image& image, const DepthInitializer& depth);

  void setPyramidSource(PyramidSource source) { pyramid_source_ = std::move(source); }
  const std::vector<FeatureTrack>& tracks() const { return tracks_; }
  const PinholeCamera& camera() const { return camera_; }

 private:
  VisionConfig config_;
  PinholeCamera camera_;
  std::vector<FeatureTrack> tracks_;
  int64_t next_feature_id_ = 0;
  vision::ImagePyramid pyramid_;  // built here unless pyramid_source_ gives the image's own
  PyramidSource pyramid_source_;
};

}  // namespace rvio::estimator
