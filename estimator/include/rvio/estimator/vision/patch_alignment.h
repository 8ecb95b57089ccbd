// Standalone 2-D patch alignment: Gauss-Newton on the photometric residual of photometric.h.
#pragma once

#include <Eigen/Core>

#include "rvio/estimator/vision/photometric.h"

namespace rvio::estimator::vision {

struct AlignmentOptions {
  PhotometricOptions photometric;
  int max_iterations = 20;       ///< per stage
  double convergence_px = 1e-3;  ///< stop when |delta| (level-0 px) is below this
  double max_step_px = 4.0;      ///< a larger step is scaled down to this length
  bool coarse_to_fine = true;    ///< first align on max_level only, then add finer levels
};

struct AlignmentResult {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< aligned level-0 pixel
  bool converged = false;
  int iterations = 0;              ///< total over all stages
  PhotometricReduction reduction;  ///< at the final pixel, all levels
};

/// Iterates c <- c + A_red^-1 b_red from `pixel0` until the step is below convergence_px. Not
/// converged if a reduction becomes invalid or the iteration budget runs out.
AlignmentResult alignPatch(const ImagePyramid& current,
                           const MultilevelPatch& reference,
                           const Eigen::Vector2d& pixel0,
                           const Eigen::Matrix2d& warp,
                           const AlignmentOptions& options = {});

}  // namespace rvio::estimator::vision
