// Tests for estimator/src/vision/feature_overlay.cpp: the markers of the feature overlay image.
#include <gtest/gtest.h>

#include <stdexcept>

#include "rvio/estimator/vision/feature_overlay.h"

using namespace rvio::estimator::vision;

namespace {
cv::Vec3b at(const cv::Mat& img, int x, int y) { return img.at<cv::Vec3b>(y, x); }
}  // namespace

TEST(VisionOverlay, ColoursMarkersByStatusAndSkipsBadOnes) {
  const cv::Mat gray(120, 160, CV_8UC1, cv::Scalar(100));
  std::vector<FeatureMarker> m(6);
  m[0].pixel = {30, 30};  // tracked: green
  m[1].pixel = {90, 30};
  m[1].status = TrackStatus::kFailedAlignment;  // red
  m[2].pixel = {30, 90};
  m[2].is_new = true;  // blue square
  m[3].pixel = {90, 90};
  m[3].status = TrackStatus::kNotInFrame;  // not drawn
  m[4].pixel = {NAN, 10};                  // skipped
  m[5].pixel = {-40, 1e9};                 // skipped
  m[0].pixel_covariance << 100, 0, 0, 25;  // 2-sigma ellipse: 20 x 10 px
  const cv::Mat out = drawFeatureOverlay(gray, m, "t=1.00 s");
  ASSERT_EQ(out.type(), CV_8UC3);
  ASSERT_EQ(out.size(), gray.size());
  // the 1-px filled centre carries the status colour
  EXPECT_EQ(at(out, 30, 30), cv::Vec3b(0, 220, 0));
  EXPECT_EQ(at(out, 90, 30), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(at(out, 30, 90), cv::Vec3b(255, 128, 0));
  EXPECT_EQ(at(out, 36, 90), cv::Vec3b(255, 128, 0));  // square edge at radius 6
  EXPECT_EQ(at(out, 90, 90), cv::Vec3b(100, 100, 100));
  // the ellipse's major axis end, 20 px right of the tracked feature
  const cv::Vec3b e = at(out, 50, 30);
  EXPECT_GT(e[1], e[0] + 40) << e;
  EXPECT_NE(at(out, 10, 12), cv::Vec3b(100, 100, 100));  // caption drawn
}

TEST(VisionOverlay, RejectsNonGrayImages) {
  EXPECT_THROW(drawFeatureOverlay(cv::Mat(), {}), std::invalid_argument);
  EXPECT_THROW(drawFeatureOverlay(cv::Mat(10, 10, CV_8UC3), {}), std::invalid_argument);
}
