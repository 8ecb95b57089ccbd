// Sampling of a warped square grid from an 8-bit image (private to the vision module).
// Cubic convolution rather than bilinear: bilinear interpolation acts as a phase-dependent blur
// that biases sub-pixel alignment by ~0.1 px on fine texture; the cubic costs 16 taps instead of 4.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace rvio::estimator::vision::detail {

/// True if every sample of the n x n grid below has its 4x4 neighbourhood inside `image`.
bool gridFits(const cv::Mat& image,
              const Eigen::Vector2d& centre,
              const Eigen::Matrix2d& warp,
              int n);

/// Samples an n x n grid (n <= 16), row-major, at  centre + W (j - (n-1)/2, i - (n-1)/2)  into
/// `out`, by cubic convolution (Keys, a = -0.5). Returns false (leaving `out` unspecified) if any
/// sample's 4x4 neighbourhood leaves the image. A pure translation (W = I) takes a separable path
/// with one set of weights for the whole grid.
bool sampleGrid(const cv::Mat& image,
                const Eigen::Vector2d& centre,
                const Eigen::Matrix2d& warp,
                int n,
                float* out);

}  // namespace rvio::estimator::vision::detail
