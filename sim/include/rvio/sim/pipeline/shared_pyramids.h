// One image pyramid per image for all the configurations of a run: the vision configurations
// (vio, radvio, rrxio) are fed the same images and would each build the same pyramid and detect
// the same FAST corners; with this they get one ImagePyramid object per image (and its corner
// memo), built by whichever asks first (estimator::PyramidSource). Same estimates as without.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>

#include "rvio/estimator/vision/image_pyramid.h"
#include "rvio/core/messages.h"

namespace rvio::sim {

class SharedPyramids {
 public:
  /// Remembers the pyramids of the last `keep` images asked for (a configuration further behind
  /// than that builds its own again: slower, not different).
  explicit SharedPyramids(std::size_t keep = 32);

  /// The pyramid of `image` with `levels` levels: one object for every call with the same stamp,
  /// pixel buffer and levels, built (cv::pyrDown) on the first. Thread-safe: callers asking for
  /// one image at once wait for the one build. The image's buffer must not change meanwhile (the
  /// stream's images are read-only).
  std::shared_ptr<const estimator::vision::ImagePyramid> get(const Image& image, int levels);

  /// How many pyramids get() built (for tests and figures).
  uint64_t built() const;

 private:
  struct Slot;
  std::size_t keep_;
  mutable std::mutex mutex_;
  std::deque<std::shared_ptr<Slot>> slots_;  // oldest first
  uint64_t built_ = 0;
};

}  // namespace rvio::sim
