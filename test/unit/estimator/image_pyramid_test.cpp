#include <gtest/gtest.h>

#include <any>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/features2d.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rvio/estimator/vision/image_pyramid.h"
#include "rvio/estimator/vision/patch.h"

using rvio::estimator::vision::ImagePyramid;
using rvio::estimator::vision::MultilevelPatch;

namespace {

// A bright Gaussian blob at a sub-pixel position on a dark background.
cv::Mat blobImage(double x0, double y0, double sigma) {
  cv::Mat img(256, 320, CV_8UC1);
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const double r2 = (x - x0) * (x - x0) + (y - y0) * (y - y0);
      img.at<uchar>(y, x) =
          static_cast<uchar>(std::lround(20.0 + 220.0 * std::exp(-0.5 * r2 / (sigma * sigma))));
    }
  }
  return img;
}

// Intensity-weighted centroid of (I - background) over the whole image.
Eigen::Vector2d centroid(const cv::Mat& img) {
  double sw = 0.0, sx = 0.0, sy = 0.0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const double w = std::max(0.0, img.at<uchar>(y, x) - 20.0);
      sw += w;
      sx += w * x;
      sy += w * y;
    }
  }
  return Eigen::Vector2d(sx / sw, sy / sw);
}

}  // namespace

TEST(VisionPyramid, LevelSizesFollowPyrDown) {
  ImagePyramid pyr;
  pyr.build(cv::Mat(540, 720, CV_8UC1, cv::Scalar(7)), 4);
  ASSERT_EQ(pyr.numLevels(), 4);
  EXPECT_EQ(pyr.level(1).cols, 360);
  EXPECT_EQ(pyr.level(2).rows, 135);
  EXPECT_EQ(pyr.level(3).cols, 90);
  EXPECT_EQ(pyr.level(3).rows, 68);
}

// The blob's centroid found on level l and mapped back must land on the level-0 centroid; a
// mapping with the box-filter offset (2^l - 1) / 2 would be 0.5 px off on level 1.
TEST(VisionPyramid, CoordinateMappingLocatesTheSameBlobOnEveryLevel) {
  const Eigen::Vector2d truth(151.3, 97.8);
  ImagePyramid pyr;
  pyr.build(blobImage(truth.x(), truth.y(), 6.0), 4);
  const Eigen::Vector2d c0 = centroid(pyr.level(0));
  EXPECT_LT((c0 - truth).norm(), 0.02);
  for (int l = 1; l < 4; ++l) {
    const Eigen::Vector2d mapped = pyr.toLevel0(centroid(pyr.level(l)), l);
    EXPECT_LT((mapped - c0).norm(), 0.05 * (1 << l)) << "level " << l;
    EXPECT_LT((pyr.toLevel(mapped, l) - centroid(pyr.level(l))).norm(), 1e-12);
  }
}

TEST(VisionPyramid, RejectsBadInput) {
  ImagePyramid pyr;
  EXPECT_THROW(pyr.build(cv::Mat(), 4), std::invalid_argument);
  EXPECT_THROW(pyr.build(cv::Mat(10, 10, CV_32F, cv::Scalar(0)), 4), std::invalid_argument);
  EXPECT_THROW(pyr.build(cv::Mat(10, 10, CV_8UC3, cv::Scalar(0)), 4), std::invalid_argument);
  EXPECT_THROW(pyr.build(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), 0), std::invalid_argument);
  EXPECT_THROW(pyr.build(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), 7), std::invalid_argument);
  EXPECT_TRUE(pyr.empty());
}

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
        ASSERT_EQ(MultilevelPatch::fits(pyr, {x, y}, 2, w), valid) << x << " " << y;
        inside += valid;
      }
    }
  }
  EXPECT_GT(inside, 100);
}

TEST(ImagePyramid, FastCornersAreCvFastOnTheLevelComputedOncePerLevelAndThreshold) {
  cv::Mat img(240, 320, CV_8UC1);
  cv::randu(img, 0, 255);
  ImagePyramid pyr;
  pyr.build(img, 3);
  for (int l = 0; l < 3; ++l) {
    for (int threshold : {5, 20}) {
      std::vector<cv::KeyPoint> expected;
      cv::FAST(pyr.level(l), expected, threshold, true);
      const std::vector<cv::KeyPoint>& got = pyr.fastCorners(l, threshold);
      ASSERT_EQ(got.size(), expected.size());
      ASSERT_FALSE(got.empty());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].pt, expected[i].pt);
        EXPECT_EQ(got[i].response, expected[i].response);
      }
      EXPECT_EQ(&pyr.fastCorners(l, threshold), &got);  // the memo, not a second detection
    }
  }
  EXPECT_NE(pyr.fastCorners(1, 5).size(), pyr.fastCorners(1, 20).size());
  // a copy shares the memo; a rebuild starts a new one
  const ImagePyramid copy = pyr;
  EXPECT_EQ(&copy.fastCorners(1, 5), &pyr.fastCorners(1, 5));
  pyr.build(blobImage(100, 100, 5), 3);
  EXPECT_NE(pyr.fastCorners(1, 5).size(), copy.fastCorners(1, 5).size());
  EXPECT_THROW(pyr.fastCorners(3, 5), std::out_of_range);
  EXPECT_THROW(ImagePyramid().fastCorners(0, 5), std::out_of_range);
}

TEST(ImagePyramid, MemoComputesEachKeyOnceAcrossThreadsAndCopies) {
  cv::Mat img(64, 80, CV_8UC1);
  cv::randu(img, 0, 255);
  ImagePyramid pyr;
  pyr.build(img, 2);
  std::atomic<int> makes{0};
  auto slowSum = [&] {
    ++makes;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // callers overlap
    return static_cast<double>(cv::sum(pyr.level(1))[0]);
  };
  std::vector<const double*> seen(4, nullptr);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] { seen[t] = &pyr.memo<double>("sum", slowSum); });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(makes.load(), 1);
  for (const double* p : seen) EXPECT_EQ(p, seen[0]);
  EXPECT_EQ(*seen[0], cv::sum(pyr.level(1))[0]);
  const ImagePyramid copy = pyr;
  EXPECT_EQ(&copy.memo<double>("sum", slowSum), seen[0]);
  EXPECT_EQ(makes.load(), 1);

  // a make() may use the memo for another key; one that throws is tried again
  const int& outer =
      pyr.memo<int>("outer", [&] { return pyr.memo<int>("inner", [] { return 6; }) + 1; });
  EXPECT_EQ(outer, 7);
  EXPECT_THROW(pyr.memo<int>("flaky", []() -> int { throw std::runtime_error("once"); }),
               std::runtime_error);
  EXPECT_EQ(pyr.memo<int>("flaky", [] { return 3; }), 3);
  EXPECT_THROW(pyr.memo<int>("sum", [] { return 0; }), std::bad_any_cast);  // key of a double

  pyr.build(img, 2);  // a new memo; the copy keeps the old one
  EXPECT_EQ(pyr.memo<int>("outer", [] { return 1; }), 1);
  EXPECT_EQ(copy.memo<int>("outer", [] { return 1; }), 7);
  EXPECT_THROW(ImagePyramid().memo<int>("x", [] { return 0; }), std::out_of_range);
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
        ASSERT_TRUE(p.isValid(l));
        for (int i = 0; i < kPatchSize; ++i) {
          for (int j = 0; j < kPatchSize; ++j) {
            const Eigen::Vector2d at =
                pyr.toLevel(c, l) + w * Eigen::Vector2d(patchOffset(j), patchOffset(i));
            EXPECT_NEAR(p.level(l).intensity[i * kPatchSize + j],
                        interpolate(pyr.level(l), at.x(), at.y()), 2e-3);
          }
        }
      }
    }
  }
}
