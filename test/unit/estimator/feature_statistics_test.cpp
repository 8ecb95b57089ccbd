// Tests for estimator/src/vision/feature_statistics.cpp: a feature's tracking statistics and
// when they remove it.
#include <gtest/gtest.h>

#include <cmath>

#include "rvio/estimator/vision/feature_statistics.h"

using rvio::estimator::vision::FeatureStatistics;
using rvio::estimator::vision::TrackStatus;

TEST(VisionStatistics, NewFeatureIsRemovedAtItsSecondFailure) {
  FeatureStatistics s;
  EXPECT_TRUE(s.isGood());
  s.record(TrackStatus::kFailedAlignment);
  s.record(TrackStatus::kFailedTracking);
  EXPECT_NEAR(s.localQuality(), 0.81, 1e-12);
  EXPECT_FALSE(s.isGood());
}

// An established feature (g ~ 1, threshold ~0.8) survives two failures and goes at the third.
TEST(VisionStatistics, EstablishedFeatureToleratesTwoFailures) {
  FeatureStatistics s;
  for (int i = 0; i < 150; ++i) s.record(TrackStatus::kTracked);
  EXPECT_NEAR(s.globalQuality(), 1.0, 1e-12);
  s.record(TrackStatus::kFailedAlignment);
  EXPECT_TRUE(s.isGood());
  s.record(TrackStatus::kFailedAlignment);
  EXPECT_TRUE(s.isGood());
  s.record(TrackStatus::kFailedAlignment);
  EXPECT_FALSE(s.isGood());
  EXPECT_EQ(s.trackedCount(), 150);
  EXPECT_EQ(s.totalCount(), 153);
  // looser bounds keep it
  EXPECT_TRUE(s.isGood(0.9 / 1.21, 0.8 / 1.21));
}

// Out of frame lowers visibility only; a long absence eventually removes it.
TEST(VisionStatistics, NotInFrameCountsAgainstVisibilityNotQuality) {
  FeatureStatistics s;
  for (int i = 0; i < 150; ++i) s.record(TrackStatus::kTracked);
  for (int i = 0; i < 5; ++i) s.record(TrackStatus::kNotInFrame);
  EXPECT_DOUBLE_EQ(s.localQuality(), 1.0);
  EXPECT_NEAR(s.localVisibility(), std::pow(0.99, 5), 1e-12);
  EXPECT_TRUE(s.isGood());
  for (int i = 0; i < 30; ++i) s.record(TrackStatus::kNotInFrame);
  EXPECT_FALSE(s.isGood());
}
