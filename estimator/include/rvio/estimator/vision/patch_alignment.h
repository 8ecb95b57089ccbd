// Standalone 2-D patch alignment: Gauss-Newton on the photometric residual of photometric.h.
#pragma once

#include <Eigen/Core>
#include <vector>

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

struct SeedOptions {
  double convergence_range_px = 10.0;  ///< alignConvergencePixelRange: one seed covers this
  int max_uni_sample = 1;              ///< alignMaxUniSample n: up to (2n+1)^2 seeds
  double sigma_factor = 2.0;           ///< the ellipse used is sigma_factor sigma
};

/// Linearisation seeds for a feature whose predicted pixel is uncertain (ROVIO's multi-seed
/// update). With the 2-sigma ellipse of `pixel_covariance` (semi-axes a_k along eigenvectors e_k),
/// an axis with a_k > convergence_range_px gets the offsets (i / n) a_k e_k, i = -n..n; a shorter
/// axis only 0. Returns the grid of combined offsets added to `pixel`, the centre first; just the
/// centre when both axes are short or the covariance is not finite.
std::vector<Eigen::Vector2d> alignmentSeeds(const Eigen::Vector2d& pixel,
                                            const Eigen::Matrix2d& pixel_covariance,
                                            const SeedOptions& options = {});

}  // namespace rvio::estimator::vision
