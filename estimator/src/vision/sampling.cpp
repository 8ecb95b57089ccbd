#include "sampling.h"

#include <cmath>
#include <type_traits>

namespace rvio::estimator::vision::detail {
namespace {

constexpr int kMaxGrid = 16;

/// Keys cubic-convolution weights of the 4 taps x0-1 .. x0+2 for the fraction t in [0, 1).
inline void cubicWeights(float t, float* w) {
  const float t2 = t * t, t3 = t2 * t;
  w[0] = -0.5f * t3 + t2 - 0.5f * t;
  w[1] = 1.5f * t3 - 2.5f * t2 + 1.0f;
  w[2] = -1.5f * t3 + 2.0f * t2 + 0.5f * t;
  w[3] = 0.5f * t3 - 0.5f * t2;
}

/// Translation only: every sample has the same fractions, so filter rows then columns.
/// kN > 0 fixes n at compile time (the loops then unroll and vectorise; same operations).
template <int kN>
void sampleTranslated(
    const cv::Mat& image, double x_first, double y_first, int n_given, float* out) {
  const int n = kN > 0 ? kN : n_given;
  const int x0 = static_cast<int>(std::floor(x_first));
  const int y0 = static_cast<int>(std::floor(y_first));
  float wx[4], wy[4];
  cubicWeights(static_cast<float>(x_first - x0), wx);
  cubicWeights(static_cast<float>(y_first - y0), wy);
  float rows[(kMaxGrid + 3) * kMaxGrid];
  for (int r = 0; r < n + 3; ++r) {
    const uchar* src = image.ptr<uchar>(y0 - 1 + r) + (x0 - 1);
    float* dst = rows + r * n;
    for (int j = 0; j < n; ++j) {
      dst[j] = wx[0] * src[j] + wx[1] * src[j + 1] + wx[2] * src[j + 2] + wx[3] * src[j + 3];
    }
  }
  for (int i = 0; i < n; ++i) {
    const float* r0 = rows + i * n;
    for (int j = 0; j < n; ++j) {
      out[i * n + j] =
          wy[0] * r0[j] + wy[1] * r0[j + n] + wy[2] * r0[j + 2 * n] + wy[3] * r0[j + 3 * n];
    }
  }
}

/// Affine grid: every sample has its own fractions. In two passes so the compiler can vectorise
/// the position and weight arithmetic over the samples (the same float operations, per sample, as
/// one sample at a time): positions and weights first, then the 16 taps per sample. kN as above.
template <int kN>
void sampleWarped(const cv::Mat& image,
                  const Eigen::Vector2d& centre,
                  const Eigen::Matrix2d& warp,
                  int n_given,
                  float* out) {
  const int n = kN > 0 ? kN : n_given;
  const double half = 0.5 * (n - 1);
  const uchar* data = image.data;
  const size_t step = image.step[0];
  constexpr int kMax = kMaxGrid * kMaxGrid;
  float tx[kMax], ty[kMax];
  int x0[kMax], y0[kMax];
  for (int i = 0; i < n; ++i) {
    const double dy = i - half;
    for (int j = 0; j < n; ++j) {
      const double dx = j - half;
      const double x = centre.x() + warp(0, 0) * dx + warp(0, 1) * dy;
      const double y = centre.y() + warp(1, 0) * dx + warp(1, 1) * dy;
      const int k = i * n + j;
      x0[k] = static_cast<int>(x);  // x, y >= 1
      y0[k] = static_cast<int>(y);
      tx[k] = static_cast<float>(x - x0[k]);
      ty[k] = static_cast<float>(y - y0[k]);
    }
  }
  const int count = n * n;
  float wx[4][kMax], wy[4][kMax];
  for (int k = 0; k < count; ++k) {
    float w[4];
    cubicWeights(tx[k], w);
    for (int c = 0; c < 4; ++c) wx[c][k] = w[c];
    cubicWeights(ty[k], w);
    for (int c = 0; c < 4; ++c) wy[c][k] = w[c];
  }
  for (int k = 0; k < count; ++k) {
    const uchar* base = data + (y0[k] - 1) * step + (x0[k] - 1);
    float v = 0.0f;
    for (int r = 0; r < 4; ++r) {
      const uchar* row = base + r * step;
      v += wy[r][k] *
           (wx[0][k] * row[0] + wx[1][k] * row[1] + wx[2][k] * row[2] + wx[3][k] * row[3]);
    }
    out[k] = v;
  }
}

}  // namespace

bool gridFits(const cv::Mat& image,
              const Eigen::Vector2d& centre,
              const Eigen::Matrix2d& warp,
              int n) {
  if (n < 1 || n > kMaxGrid || image.empty()) return false;
  const double half = 0.5 * (n - 1);
  // the grid is a parallelogram: its four corners bound every sample
  const double max_x = image.cols - 2.0, max_y = image.rows - 2.0;
  if (warp == Eigen::Matrix2d::Identity()) {
    // the corners below then are centre ± half exactly (1·d + 0·d' = d): the same four tests
    const double x_lo = centre.x() - half, x_hi = centre.x() + half;
    const double y_lo = centre.y() - half, y_hi = centre.y() + half;
    return x_lo >= 1.0 && y_lo >= 1.0 && x_hi >= 1.0 && y_hi >= 1.0 && x_lo < max_x &&
           y_lo < max_y && x_hi < max_x && y_hi < max_y;
  }
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d d((c & 1) ? half : -half, (c & 2) ? half : -half);
    const Eigen::Vector2d p = centre + warp * d;
    if (!(p.x() >= 1.0 && p.y() >= 1.0 && p.x() < max_x && p.y() < max_y)) return false;
  }
  return true;
}

bool sampleGrid(const cv::Mat& image,
                const Eigen::Vector2d& centre,
                const Eigen::Matrix2d& warp,
                int n,
                float* out) {
  if (!gridFits(image, centre, warp, n)) return false;
  const double half = 0.5 * (n - 1);
  const bool translated = warp == Eigen::Matrix2d::Identity();
  // the patch (6) and the bordered patch (8) sizes get loops of fixed length
  auto sample = [&](auto fixed) {
    constexpr int kN = decltype(fixed)::value;
    if (translated) {
      sampleTranslated<kN>(image, centre.x() - half, centre.y() - half, n, out);
    } else {
      sampleWarped<kN>(image, centre, warp, n, out);
    }
  };
  if (n == 8) {
    sample(std::integral_constant<int, 8>());
  } else if (n == 6) {
    sample(std::integral_constant<int, 6>());
  } else {
    sample(std::integral_constant<int, 0>());
  }
  return true;
}

}  // namespace rvio::estimator::vision::detail
