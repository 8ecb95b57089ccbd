// Sampling of a warped square grid from an 8-bit image (private to the vision module).
// Cubic convolution rather than bilinear: bilinear interpolation acts as a phase-dependent blur
// that biases sub-pixel alignment by ~0.1 px on fine texture; the cubic costs 16 taps instead of 4.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>

namespace rvio::estimator::vision::detail {

/// Samples an n x n grid, row-major, at  centre + W (j - (n-1)/2, i - (n-1)/2)  into `out`, by
/// cubic convolution (Keys, a = -0.5). Returns false (leaving `out` unspecified) if any sample's
/// 4x4 neighbourhood leaves the image.
inline bool sampleGrid(const cv::Mat& image,
                       const Eigen::Vector2d& centre,
                       const Eigen::Matrix2d& warp,
                       int n,
                       float* out) {
  const double half = 0.5 * (n - 1);
  // the grid is a parallelogram: checking its four corners bounds every sample
  const double max_x = image.cols - 2.0, max_y = image.rows - 2.0;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d d((c & 1) ? half : -half, (c & 2) ? half : -half);
    const Eigen::Vector2d p = centre + warp * d;
    if (!(p.x() >= 1.0 && p.y() >= 1.0 && p.x() < max_x && p.y() < max_y)) return false;
  }
  const uchar* data = image.data;
  const size_t step = image.step[0];
  auto weights = [](float t, float* w) {
    const float t2 = t * t, t3 = t2 * t;
    w[0] = -0.5f * t3 + t2 - 0.5f * t;
    w[1] = 1.5f * t3 - 2.5f * t2 + 1.0f;
    w[2] = -1.5f * t3 + 2.0f * t2 + 0.5f * t;
    w[3] = 0.5f * t3 - 0.5f * t2;
  };
  for (int i = 0; i < n; ++i) {
    const double dy = i - half;
    for (int j = 0; j < n; ++j) {
      const double dx = j - half;
      const double x = centre.x() + warp(0, 0) * dx + warp(0, 1) * dy;
      const double y = centre.y() + warp(1, 0) * dx + warp(1, 1) * dy;
      const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
      float wx[4], wy[4];
      weights(static_cast<float>(x - x0), wx);
      weights(static_cast<float>(y - y0), wy);
      const uchar* base = data + (y0 - 1) * step + (x0 - 1);
      float v = 0.0f;
      for (int r = 0; r < 4; ++r) {
        const uchar* row = base + r * step;
        v += wy[r] * (wx[0] * row[0] + wx[1] * row[1] + wx[2] * row[2] + wx[3] * row[3]);
      }
      out[i * n + j] = v;
    }
  }
  return true;
}

}  // namespace rvio::estimator::vision::detail
