#include "rvio/estimator/vision/patch_alignment.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>

namespace rvio::estimator::vision {

AlignmentResult alignPatch(const ImagePyramid& current,
                           const MultilevelPatch& reference,
                           const Eigen::Vector2d& pixel0,
                           const Eigen::Matrix2d& warp,
                           const AlignmentOptions& options) {
  AlignmentResult result;
  result.pixel = pixel0;
  const int min_level = options.photometric.min_level;
  const int max_level = options.photometric.max_level;
  const int first = options.coarse_to_fine ? max_level : min_level;
  for (int finest = first; finest >= min_level; --finest) {
    PhotometricOptions stage = options.photometric;
    stage.min_level = finest;
    bool stage_converged = false;
    for (int it = 0; it < options.max_iterations; ++it) {
      ++result.iterations;
      const PhotometricReduction r =
          reducePhotometric(current, reference, result.pixel, warp, stage);
      if (!r.valid) return result;
      // A_red delta = b_red, A_red upper triangular
      Eigen::Vector2d delta;
      delta.y() = r.b_red.y() / r.A_red(1, 1);
      delta.x() = (r.b_red.x() - r.A_red(0, 1) * delta.y()) / r.A_red(0, 0);
      const double norm = delta.norm();
      if (!(norm < 1e6)) return result;
      if (norm > options.max_step_px) delta *= options.max_step_px / norm;
      result.pixel += delta;
      if (norm < options.convergence_px) {
        stage_converged = true;
        break;
      }
    }
    if (!stage_converged) return result;
  }
  result.reduction = reducePhotometric(current, reference, result.pixel, warp, options.photometric);
  result.converged = result.reduction.valid;
  return result;
}

std::vector<Eigen::Vector2d> alignmentSeeds(const Eigen::Vector2d& pixel,
                                            const Eigen::Matrix2d& pixel_covariance,
                                            const SeedOptions& options) {
  std::vector<Eigen::Vector2d> seeds{pixel};
  const Eigen::Matrix2d cov = 0.5 * (pixel_covariance + pixel_covariance.transpose());
  const int n = options.max_uni_sample;
  if (!cov.allFinite() || !pixel.allFinite() || n < 1) return seeds;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d step[2];
  int count[2];
  for (int k = 0; k < 2; ++k) {
    const double a = options.sigma_factor * std::sqrt(std::max(eig.eigenvalues()(k), 0.0));
    const bool wide = a > options.convergence_range_px;
    step[k] = wide ? Eigen::Vector2d(eig.eigenvectors().col(k) * (a / n)) : Eigen::Vector2d::Zero();
    count[k] = wide ? n : 0;
  }
  for (int i = -count[0]; i <= count[0]; ++i) {
    for (int j = -count[1]; j <= count[1]; ++j) {
      if (i != 0 || j != 0) seeds.push_back(pixel + i * step[0] + j * step[1]);
    }
  }
  return seeds;
}

}  // namespace rvio::estimator::vision
