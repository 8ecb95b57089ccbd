// Multilevel image patches: 6x6 intensities and gradients per pyramid level.
#pragma once

#include <Eigen/Core>
#include <array>

#include "rvio/estimator/vision/image_pyramid.h"

namespace rvio::estimator::vision {

/// Side of a patch in pixels (ROVIO's patchSize). Fixed so patches are small fixed-size arrays.
inline constexpr int kPatchSize = 6;
inline constexpr int kPatchArea = kPatchSize * kPatchSize;

/// Patch coordinates: pixel (i, j) of a patch (row i, column j) sits at the offset
///   d_ij = (j - (kPatchSize - 1) / 2, i - (kPatchSize - 1) / 2)   (-2.5 .. 2.5 for 6x6)
/// from the patch centre, in pixels of the level it was sampled on. With a 2x2 affine warp W the
/// sample position on level l is  c_l + W d_ij  (c_l: the centre mapped to level l).
inline double patchOffset(int index) { return index - 0.5 * (kPatchSize - 1); }

/// One patch on one level: intensities and their central-difference gradients with respect to
/// the patch coordinates (computed from a 1-pixel border, i.e. an 8x8 sample). Row-major arrays.
struct Patch {
  std::array<float, kPatchArea> intensity{};
  std::array<float, kPatchArea> dx{};  ///< dI/dd_x, intensity per level-l pixel
  std::array<float, kPatchArea> dy{};  ///< dI/dd_y
  bool valid = false;                  ///< every sample (with border) lay inside the image
};

/// A feature's reference appearance: one Patch per pyramid level 0..numLevels()-1.
class MultilevelPatch {
 public:
  MultilevelPatch() = default;

  /// Samples levels 0..max_level of `pyramid` around the level-0 pixel `pixel0` (cubic
  /// convolution), with the affine warp `warp` (identity: an axis-aligned patch). A level whose 8x8
  /// bordered sample does not fit inside that level's image is marked invalid; nothing throws.
  static MultilevelPatch extract(const ImagePyramid& pyramid,
                                 const Eigen::Vector2d& pixel0,
                                 int max_level,
                                 const Eigen::Matrix2d& warp = Eigen::Matrix2d::Identity());

  /// Like extract(), but only samples levels min_level..max_level (the others stay invalid).
  static MultilevelPatch extractLevels(const ImagePyramid& pyramid,
                                       const Eigen::Vector2d& pixel0,
                                       int min_level,
                                       int max_level,
                                       const Eigen::Matrix2d& warp = Eigen::Matrix2d::Identity());

  /// True if extract() would give valid patches on every level 0..max_level (no sampling; use
  /// it as the "in frame" test of a predicted feature).
  static bool fits(const ImagePyramid& pyramid,
                   const Eigen::Vector2d& pixel0,
                   int max_level,
                   const Eigen::Matrix2d& warp = Eigen::Matrix2d::Identity());

  int numLevels() const { return num_levels_; }
  const Patch& level(int l) const { return patches_[l]; }
  bool isValid(int l) const { return l >= 0 && l < num_levels_ && patches_[l].valid; }
  /// True if every level in [min_level, max_level] is valid.
  bool isValidRange(int min_level, int max_level) const;

  /// Structure tensor H = sum_l 0.25^l sum_px g g^T over the valid levels in [min_level,
  /// max_level], normalised by (valid levels x kPatchArea). 0.25^l converts level-l gradients to
  /// level-0 pixels. Zero if no level is valid.
  Eigen::Matrix2d structureTensor(int min_level, int max_level) const;
  /// ROVIO's detection/refresh score: trace of structureTensor (the sum of both eigenvalues).
  double score(int min_level, int max_level) const {
    return structureTensor(min_level, max_level).trace();
  }
  /// Shi-Tomasi score: the smaller eigenvalue of structureTensor.
  double shiTomasiScore(int min_level, int max_level) const;

 private:
  int num_levels_ = 0;
  std::array<Patch, kMaxPyramidLevels> patches_{};
};

}  // namespace rvio::estimator::vision
