#include "rvio/estimator/vision/image_pyramid.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace rvio::estimator::vision {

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
}

}  // namespace rvio::estimator::vision
