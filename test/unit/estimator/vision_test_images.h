// Procedural, seeded test images for the vision unit tests (no renderer, no files), and a
// reference/current pair of them with the features detected on the reference.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "rvio/core/random.h"
#include "rvio/estimator/vision/feature_detector.h"
#include "rvio/estimator/vision/image_pyramid.h"

namespace rvio::test {

/// A texture of Gaussian blobs; render() draws it translated by `shift` (content at p moves to
/// p + shift), exactly, because the blobs are evaluated analytically at every pixel centre.
class BlobTexture {
 public:
  BlobTexture(uint64_t seed,
              int width,
              int height,
              int num_blobs = 900,
              double min_sigma = 3.0,
              double max_sigma = 8.0,
              double contrast = 1.0)
      : w_(width), h_(height) {
    const rvio::RandomStream rng(seed, "vision_test.blobs");
    for (int i = 0; i < num_blobs; ++i) {
      Blob b;
      b.x = -20.0 + (width + 40.0) * rng.uniform(i, 0);
      b.y = -20.0 + (height + 40.0) * rng.uniform(i, 1);
      b.sigma = min_sigma + (max_sigma - min_sigma) * rng.uniform(i, 2);
      b.amplitude =
          (rng.uniform(i, 3) < 0.5 ? -1.0 : 1.0) * contrast * (60.0 + 80.0 * rng.uniform(i, 4));
      blobs_.push_back(b);
    }
  }

  /// 8-bit image of the texture shifted by `shift`, with intensities in 28..228 before
  /// gain * I + offset (then rounded and clamped to 0..255).
  cv::Mat render(const Eigen::Vector2d& shift = Eigen::Vector2d::Zero(),
                 double gain = 1.0,
                 double offset = 0.0) const {
    cv::Mat f(h_, w_, CV_64F, cv::Scalar(0.0));
    for (const Blob& b : blobs_) {
      const double cx = b.x + shift.x(), cy = b.y + shift.y();
      const int r = static_cast<int>(std::ceil(4.0 * b.sigma));
      const double k = -0.5 / (b.sigma * b.sigma);
      for (int y = std::max(0, static_cast<int>(cy) - r);
           y <= std::min(h_ - 1, static_cast<int>(cy) + r);
           ++y) {
        double* row = f.ptr<double>(y);
        for (int x = std::max(0, static_cast<int>(cx) - r);
             x <= std::min(w_ - 1, static_cast<int>(cx) + r);
             ++x) {
          const double dx = x - cx, dy = y - cy;
          row[x] += b.amplitude * std::exp(k * (dx * dx + dy * dy));
        }
      }
    }
    cv::Mat out(h_, w_, CV_8UC1);
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) {
        // a smooth, pointwise compression keeps the shift exact and avoids saturation
        const double v = gain * (128.0 + 100.0 * std::tanh(f.at<double>(y, x) / 100.0)) + offset;
        out.at<uchar>(y, x) = static_cast<uchar>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
    return out;
  }

 private:
  struct Blob {
    double x, y, sigma, amplitude;
  };
  int w_, h_;
  std::vector<Blob> blobs_;
};

/// A reference pyramid, the current one of the same texture shifted by `shift` (and re-lit) and
/// up to 20 features detected on the reference.
struct ShiftedScene {
  estimator::vision::ImagePyramid ref, cur;
  std::vector<estimator::vision::DetectedFeature> features;
};

/// The blob texture of seed 42 on 360 x 280 px (`smooth`: fewer, larger, fainter blobs).
inline ShiftedScene shiftedScene(const Eigen::Vector2d& shift,
                                 double gain = 1.0,
                                 double offset = 0.0,
                                 bool smooth = false) {
  const BlobTexture tex =
      smooth ? BlobTexture(42, 360, 280, 300, 6, 15, 0.3) : BlobTexture(42, 360, 280);
  ShiftedScene s;
  s.ref.build(tex.render(), 4);
  s.cur.build(tex.render(shift, gain, offset), 4);
  estimator::vision::DetectorOptions opt;
  opt.bucket_radius_px = 40.0;  // a small image: pack the features closer than the default
  s.features = estimator::vision::detectFeatures(s.ref, {}, 20, opt);
  return s;
}

}  // namespace rvio::test
