#include "rvio/estimator/update/frame_update.h"

namespace rvio::estimator {

ImageFrameUpdate::ImageFrameUpdate(const PinholeIntrinsics& intrinsics, const VisionConfig& config,
                                   int max_features)
    : config_(config), camera_(intrinsics), tracks_(max_features) {}

FrameUpdateCounts ImageFrameUpdate::update(FilterState& x, const Image& image,
                                           const DepthInitializer& depth) {
  const int levels = config_.pyramid_levels;
  const std::shared_ptr<const vision::ImagePyramid> shared =
      pyramid_source_ ? pyramid_source_(image, levels) : nullptr;
  const bool use_shared = shared && shared->numLevels() == levels &&
                          shared->level(0).data == image.gray.data &&
                          shared->level(0).size() == image.gray.size();
  if (!use_shared) pyramid_.build(image.gray, levels);
  const vision::ImagePyramid& pyr = use_shared ? *shared : pyramid_;
  FrameUpdateCounts c;
  c.update = updateImage(x, tracks_, pyr, camera_, config_);
  c.management =
      manageFeatures(x, tracks_, pyr, camera_, config_, image.t_ns, next_feature_id_, depth);
  return c;
}

}  // namespace rvio::estimator
