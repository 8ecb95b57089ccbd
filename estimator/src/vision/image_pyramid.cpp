#include "rvio/estimator/vision/image_pyramid.h"

#include <map>
#include <mutex>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <utility>

namespace rvio::estimator::vision {

struct ImagePyramid::Memo {
  std::mutex mutex;
  std::map<std::pair<int, int>, std::vector<cv::KeyPoint>> corners;  // (level, threshold)
  /// memo(): one entry per key, filled once; the map's lock is not held while make() runs.
  struct Derived {
    std::once_flag once;
    std::any value;
  };
  std::mutex derived_mutex;
  std::map<std::string, std::shared_ptr<Derived>> derived;
};

void ImagePyramid::build(const cv::Mat& gray, int num_levels) {
  if (num_levels < 1 || num_levels > kMaxPyramidLevels) {
    throw std::invalid_argument("ImagePyramid: num_levels " + std::to_string(num_levels) +
                                " outside [1, " + std::to_string(kMaxPyramidLevels) + "]");
  }
  if (gray.empty() || gray.type() != CV_8UC1) {
    throw std::invalid_argument("ImagePyramid: the image must be a non-empty CV_8UC1 matrix");
  }
  levels_[0] = gray;
  offsets_[0].setZero();
  for (int l = 1; l < num_levels; ++l) {
    cv::pyrDown(levels_[l - 1], levels_[l]);
    // pyrDown centres output pixel i on input pixel 2i: no shift of the origin
    offsets_[l] = offsets_[l - 1];
  }
  for (int l = num_levels; l < kMaxPyramidLevels; ++l) levels_[l].release();
  num_levels_ = num_levels;
  memo_ = std::make_shared<Memo>();
}

const std::vector<cv::KeyPoint>& ImagePyramid::fastCorners(int l, int threshold) const {
  if (l < 0 || l >= num_levels_) {
    throw std::out_of_range("ImagePyramid::fastCorners: level " + std::to_string(l) +
                            " of a pyramid with " + std::to_string(num_levels_) + " levels");
  }
  std::lock_guard lock(memo_->mutex);
  const auto key = std::make_pair(l, threshold);
  auto it = memo_->corners.find(key);
  if (it == memo_->corners.end()) {
    std::vector<cv::KeyPoint> found;
    cv::FAST(levels_[l], found, threshold, true);
    it = memo_->corners.emplace(key, std::move(found)).first;
  }
  return it->second;
}

const std::any& ImagePyramid::memoSlot(const std::string& key,
                                       const std::function<std::any()>& make) const {
  if (!memo_) throw std::out_of_range("ImagePyramid::memo: the pyramid was never built");
  std::shared_ptr<Memo::Derived> entry;
  {
    std::lock_guard lock(memo_->derived_mutex);
    std::shared_ptr<Memo::Derived>& slot = memo_->derived[key];
    if (!slot) slot = std::make_shared<Memo::Derived>();
    entry = slot;
  }
  std::call_once(entry->once, [&] { entry->value = make(); });
  return entry->value;
}

}  // namespace rvio::estimator::vision
