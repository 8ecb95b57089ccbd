#include "rvio/estimator/vision/patch.h"

#include <algorithm>
#include <cmath>

#include "sampling.h"

namespace rvio::estimator::vision {

namespace {
constexpr int kBordered = kPatchSize + 2;
}

MultilevelPatch MultilevelPatch::extract(const ImagePyramid& pyramid,
                                         const Eigen::Vector2d& pixel0,
                                         int max_level,
                                         const Eigen::Matrix2d& warp) {
  return extractLevels(pyramid, pixel0, 0, max_level, warp);
}

bool MultilevelPatch::fits(const ImagePyramid& pyramid,
                           const Eigen::Vector2d& pixel0,
                           int max_level,
                           const Eigen::Matrix2d& warp) {
  if (max_level < 0 || max_level >= pyramid.numLevels() || !pixel0.allFinite()) return false;
  for (int l = 0; l <= max_level; ++l) {
    if (!detail::gridFits(pyramid.level(l), pyramid.toLevel(pixel0, l), warp, kBordered)) {
      return false;
    }
  }
  return true;
}

MultilevelPatch MultilevelPatch::extractLevels(const ImagePyramid& pyramid,
                                               const Eigen::Vector2d& pixel0,
                                               int min_level,
                                               int max_level,
                                               const Eigen::Matrix2d& warp) {
  MultilevelPatch mp;
  mp.num_levels_ = std::clamp(max_level + 1, 0, pyramid.numLevels());
  float sample[kBordered * kBordered];
  for (int l = std::max(min_level, 0); l < mp.num_levels_; ++l) {
    Patch& p = mp.patches_[l];
    p.valid =
        pixel0.allFinite() &&
        detail::sampleGrid(pyramid.level(l), pyramid.toLevel(pixel0, l), warp, kBordered, sample);
    if (!p.valid) continue;
    for (int i = 0; i < kPatchSize; ++i) {
      for (int j = 0; j < kPatchSize; ++j) {
        const float* s = sample + (i + 1) * kBordered + (j + 1);
        const int k = i * kPatchSize + j;
        p.intensity[k] = s[0];
        p.dx[k] = 0.5f * (s[1] - s[-1]);
        p.dy[k] = 0.5f * (s[kBordered] - s[-kBordered]);
      }
    }
  }
  return mp;
}

bool MultilevelPatch::isValidRange(int min_level, int max_level) const {
  if (min_level < 0 || max_level >= num_levels_ || min_level > max_level) return false;
  for (int l = min_level; l <= max_level; ++l) {
    if (!patches_[l].valid) return false;
  }
  return true;
}

Eigen::Matrix2d MultilevelPatch::structureTensor(int min_level, int max_level) const {
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  int count = 0;
  for (int l = std::max(min_level, 0); l <= std::min(max_level, num_levels_ - 1); ++l) {
    const Patch& p = patches_[l];
    if (!p.valid) continue;
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (int k = 0; k < kPatchArea; ++k) {
      xx += p.dx[k] * p.dx[k];
      xy += p.dx[k] * p.dy[k];
      yy += p.dy[k] * p.dy[k];
    }
    const double w = ImagePyramid::scale(l) * ImagePyramid::scale(l);  // 0.25^l
    h(0, 0) += w * xx;
    h(0, 1) += w * xy;
    h(1, 1) += w * yy;
    ++count;
  }
  if (count == 0) return h;
  h(1, 0) = h(0, 1);
  return h / static_cast<double>(count * kPatchArea);
}

double MultilevelPatch::shiTomasiScore(int min_level, int max_level) const {
  const Eigen::Matrix2d h = structureTensor(min_level, max_level);
  const double half_trace = 0.5 * h.trace();
  const double d = 0.5 * (h(0, 0) - h(1, 1));
  return half_trace - std::sqrt(d * d + h(0, 1) * h(0, 1));
}

}  // namespace rvio::estimator::vision
