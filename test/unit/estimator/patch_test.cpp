// Tests for estimator/src/vision/patch.cpp: the multilevel patch's gradients and score, its
// validity at the borders (fits() against extract()), and its samples against cubic convolution.
#include "rvio/estimator/vision/patch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "rvio/estimator/vision/image_pyramid.h"
#include "support/matrix_near.h"

using rvio::estimator::vision::ImagePyramid;
using rvio::estimator::vision::MultilevelPatch;

// Gradients of a linear ramp I = 2x + 3y are exact under bilinear sampling and central
// differences; the trace score weights level l by 0.25^l, so it is level-independent here.
TEST(VisionPatch, RampGradientsAndScore) {
  cv::Mat img(200, 200, CV_8UC1);
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) img.at<uchar>(y, x) = static_cast<uchar>((x + y) / 2);
  }
  ImagePyramid pyr;
  pyr.build(img, 3);
  const MultilevelPatch p = MultilevelPatch::extract(pyr, Eigen::Vector2d(100.2, 99.7), 2);
  ASSERT_TRUE(p.isValidRange(0, 2));
  for (int l = 0; l < 3; ++l) {
    // slope 0.5 per level-0 pixel, 0.5 * 2^l per level-l pixel (up to the uint8 rounding)
    EXPECT_NEAR(p.level(l).dx[14], 0.5 * (1 << l), 0.5) << "level " << l;
    EXPECT_NEAR(p.level(l).dy[14], 0.5 * (1 << l), 0.5) << "level " << l;
  }
  EXPECT_NEAR(p.score(1, 2), 0.5, 0.1);
  EXPECT_NEAR(p.shiTomasiScore(1, 2), 0.0, 0.05);  // a ramp has one direction only
}

TEST(VisionPatch, InvalidNearTheBorderAndForNonFinitePixels) {
  ImagePyramid pyr;
  pyr.build(cv::Mat(100, 100, CV_8UC1, cv::Scalar(50)), 3);
  EXPECT_TRUE(MultilevelPatch::extract(pyr, Eigen::Vector2d(50, 50), 2).isValidRange(0, 2));
  const MultilevelPatch edge = MultilevelPatch::extract(pyr, Eigen::Vector2d(6, 50), 2);
  EXPECT_TRUE(edge.isValid(0));   // 8x8 fits at level 0
  EXPECT_FALSE(edge.isValid(2));  // not at level 2 (16 level-0 px half-width)
  EXPECT_FALSE(MultilevelPatch::extract(pyr, Eigen::Vector2d(NAN, 50), 2).isValid(0));
  EXPECT_FALSE(MultilevelPatch::extract(pyr, Eigen::Vector2d(-1e9, 50), 2).isValid(0));
  EXPECT_DOUBLE_EQ(MultilevelPatch::extract(pyr, Eigen::Vector2d(50, 50), 2).score(0, 2), 0.0);
}

// An axis-aligned 8x8 bordered patch fits iff every sample x lies in [1, cols - 2) (and y in
// [1, rows - 2)): with half-width 3.5 exactly centre x in [4.5, cols - 5.5), to the last bit.
TEST(VisionPatch, AxisAlignedFitsIsExactAtEveryBorder) {
  ImagePyramid pyr;
  pyr.build(cv::Mat(80, 100, CV_8UC1, cv::Scalar(50)), 1);
  const double lo = 4.5, hi_x = 94.5, hi_y = 74.5;
  const double below = -std::numeric_limits<double>::infinity();
  auto fits = [&](double x, double y) { return MultilevelPatch::fits(pyr, {x, y}, 0); };
  EXPECT_TRUE(fits(lo, lo));
  EXPECT_TRUE(fits(std::nextafter(hi_x, below), std::nextafter(hi_y, below)));
  EXPECT_FALSE(fits(std::nextafter(lo, below), 40.0));
  EXPECT_FALSE(fits(50.0, std::nextafter(lo, below)));
  EXPECT_FALSE(fits(hi_x, 40.0));
  EXPECT_FALSE(fits(50.0, hi_y));
  EXPECT_FALSE(fits(NAN, 40.0));
  EXPECT_FALSE(fits(50.0, std::numeric_limits<double>::infinity()));
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(lo, lo), Eigen::Vector2d(94.4, 74.4)}) {
    EXPECT_TRUE(MultilevelPatch::extract(pyr, p, 0).isValid(0));  // and samples in bounds
  }
}

// fits() is the sampling-free twin of extract()'s validity, including near every border.
TEST(VisionPatch, FitsAgreesWithExtract) {
  ImagePyramid pyr;
  pyr.build(cv::Mat(91, 123, CV_8UC1, cv::Scalar(50)), 4);
  const Eigen::Matrix2d warp = (Eigen::Matrix2d() << 1.1, 0.2, -0.1, 0.9).finished();
  int inside = 0;
  for (double y = -3; y < 95; y += 1.7) {
    for (double x = -3; x < 127; x += 1.3) {
      for (const Eigen::Matrix2d& w : {Eigen::Matrix2d::Identity().eval(), warp}) {
        const bool valid = MultilevelPatch::extract(pyr, {x, y}, 2, w).isValidRange(0, 2);
        ASSERT_EQ(MultilevelPatch::fits(pyr, {x, y}, 2, w), valid)
            << "centre (" << x << ", " << y << "), " << (w == warp ? "warped" : "unwarped");
        inside += valid;
      }
    }
  }
  EXPECT_GT(inside, 100);
}

namespace {

/// Keys cubic convolution (a = -0.5) written as a kernel of the distance: the definition the
/// sampler's per-fraction weights implement.
double keys(double s) {
  s = std::abs(s);
  if (s < 1.0) return 1.5 * s * s * s - 2.5 * s * s + 1.0;
  if (s < 2.0) return -0.5 * s * s * s + 2.5 * s * s - 4.0 * s + 2.0;
  return 0.0;
}

double interpolate(const cv::Mat& img, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  double v = 0.0;
  for (int r = y0 - 1; r <= y0 + 2; ++r) {
    for (int c = x0 - 1; c <= x0 + 2; ++c) v += keys(x - c) * keys(y - r) * img.at<uchar>(r, c);
  }
  return v;
}

}  // namespace

TEST(VisionPatch, SamplesAreTheCubicConvolutionAtTheWarpedGrid) {
  using rvio::estimator::vision::kPatchSize;
  using rvio::estimator::vision::patchOffset;
  cv::Mat img(120, 160, CV_8UC1);
  cv::randu(img, 0, 255);
  ImagePyramid pyr;
  pyr.build(img, 2);
  Eigen::Matrix2d tilted;
  tilted << 1.1, 0.2, -0.15, 0.9;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(40, 30), Eigen::Vector2d(40.3, 30.7)}) {
    for (const Eigen::Matrix2d& w : {Eigen::Matrix2d(Eigen::Matrix2d::Identity()), tilted}) {
      const MultilevelPatch p = MultilevelPatch::extractLevels(pyr, c, 0, 1, w);
      for (int l = 0; l <= 1; ++l) {
        SCOPED_TRACE("centre " + rvio::test::str(c) + (w == tilted ? ", tilted" : ", unwarped") +
                     ", level " + std::to_string(l));
        ASSERT_TRUE(p.isValid(l));
        for (int i = 0; i < kPatchSize; ++i) {
          for (int j = 0; j < kPatchSize; ++j) {
            const Eigen::Vector2d at =
                pyr.toLevel(c, l) + w * Eigen::Vector2d(patchOffset(j), patchOffset(i));
            EXPECT_NEAR(p.level(l).intensity[i * kPatchSize + j],
                        interpolate(pyr.level(l), at.x(), at.y()),
                        2e-3);
          }
        }
      }
    }
  }
}
