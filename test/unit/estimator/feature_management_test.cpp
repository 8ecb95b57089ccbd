// Tests for estimator/src/vision/feature_management.cpp: which features are removed, when a
// patch is refreshed, and a new feature's initial inverse distance.
#include <gtest/gtest.h>

#include <cmath>

#include "rvio/estimator/vision/feature_management.h"

using namespace rvio::estimator::vision;

namespace {

FeatureStatistics history(int tracked, int failed_after) {
  FeatureStatistics s;
  for (int i = 0; i < tracked; ++i) s.record(TrackStatus::kTracked);
  for (int i = 0; i < failed_after; ++i) s.record(TrackStatus::kFailedAlignment);
  return s;
}

}  // namespace

TEST(VisionFeatureManagement, RemovesBadFeaturesFirst) {
  const FeatureStatistics good = history(150, 0), bad = history(150, 3), fresh_fail = history(0, 2);
  // 4 slots: required free = 0.75 * 4 - 2 tracked = 1; the bad ones already free two
  const std::vector<SlotState> slots = {
      {&good, true}, {&bad, false}, {&fresh_fail, false}, {&good, true}};
  EXPECT_EQ(selectFeaturesToRemove(slots), (std::vector<int>{1, 2}));
}

// Few tracked features: untracked ones go under stricter and stricter bounds until
// min_good_fraction N - tracked slots are free; tracked ones are never removed this way.
TEST(VisionFeatureManagement, StricterBoundsFreeSlotsWhenFewAreTracked) {
  const FeatureStatistics tracked = history(150, 0);
  const FeatureStatistics one_miss = history(150, 1);  // good at 1.0x and 1.1x, not at 1.21x
  const FeatureStatistics two_miss = history(150, 2);  // good at 1.0x, not at 1.1x
  std::vector<SlotState> slots(8, {&tracked, true});
  slots[2] = {&one_miss, false};
  slots[5] = {&two_miss, false};
  slots[6] = {nullptr, false};
  // N = 8, tracked 5: required free = 6 - 5 = 1, one slot free already: nothing removed
  EXPECT_TRUE(selectFeaturesToRemove(slots).empty());
  // tracked 3: required free = 3; first pass (1.1x) removes two_miss, second (1.21x) one_miss
  slots[0].tracked_this_frame = slots[1].tracked_this_frame = false;
  const std::vector<int> removed = selectFeaturesToRemove(slots);
  ASSERT_EQ(removed.size(), 2u);
  EXPECT_EQ(removed[0], 5);
  EXPECT_EQ(removed[1], 2);
  // all features tracked this frame: never removed by the scaling, and the loop ends
  std::vector<SlotState> all_tracked(4, {&one_miss, true});
  EXPECT_TRUE(selectFeaturesToRemove(all_tracked, {0.9, 0.8, 2.0, 1.1}).empty());
  EXPECT_TRUE(selectFeaturesToRemove({}).empty());
}

TEST(VisionFeatureManagement, PatchRefreshRule) {
  EXPECT_TRUE(shouldRefreshPatch(true, 1.0, 8.0, 10.0));
  EXPECT_FALSE(shouldRefreshPatch(false, 2.0, 8.0, 10.0));  // not tracked
  EXPECT_FALSE(shouldRefreshPatch(true, 0.9, 8.0, 10.0));   // too soon
  EXPECT_FALSE(shouldRefreshPatch(true, 2.0, 7.0, 10.0));   // < 0.75 x old
  EXPECT_FALSE(shouldRefreshPatch(true, 2.0, 4.0, 4.5));    // < 5 absolute
}

TEST(VisionFeatureManagement, MedianInverseDistanceWithFallback) {
  std::vector<DepthVote> v = {{0.2, 0.1, true}, {0.5, 0.1, true}, {0.25, 0.2, true}};
  EXPECT_DOUBLE_EQ(initialInverseDistance(v), 0.1);  // 3 votes are not enough: the 10 m fallback
  v.push_back({0.1, 0.05, true});
  EXPECT_DOUBLE_EQ(initialInverseDistance(v), 0.225);  // median of 0.1 0.2 0.25 0.5
  v.push_back({0.3, 0.5, true});                       // too uncertain
  v.push_back({0.01, 0.1, false});                     // behind
  v.push_back({NAN, 0.1, true});                       // broken
  EXPECT_DOUBLE_EQ(initialInverseDistance(v), 0.225);
  v.push_back({0.4, 0.1, true});
  EXPECT_DOUBLE_EQ(initialInverseDistance(v), 0.25);  // odd count: middle one
}
