// Tests for estimator/src/vision/image_pyramid.cpp: the level sizes and coordinate mapping, bad
// input, the per-level FAST corners and the memo.
#include "rvio/estimator/vision/image_pyramid.h"

#include <gtest/gtest.h>

#include <any>
#include <atomic>
#include <chrono>
#include <cmath>
#include <opencv2/features2d.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using rvio::estimator::vision::ImagePyramid;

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

TEST(ImagePyramid, FastCornersAreCvFastOnTheLevelComputedOncePerLevelAndThreshold) {
  cv::Mat img(240, 320, CV_8UC1);
  cv::randu(img, 0, 255);
  ImagePyramid pyr;
  pyr.build(img, 3);
  for (int l = 0; l < 3; ++l) {
    for (int threshold : {5, 20}) {
      SCOPED_TRACE("level " + std::to_string(l) + ", threshold " + std::to_string(threshold));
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
