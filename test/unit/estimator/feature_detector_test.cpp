// Tests for estimator/src/vision/feature_detector.cpp: FAST candidates on known corners, the
// bucketing, the valid radius, the per-cell pre-selection and the memoised candidates.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "rvio/estimator/vision/feature_detector.h"
#include "vision_test_images.h"

using namespace rvio::estimator::vision;

namespace {

// Bright 40x40 squares on black on a 5 x 4 grid; returns the image and the square corners
// (pixel-edge positions in pixel-centre coordinates).
cv::Mat squaresImage(std::vector<Eigen::Vector2d>* corners) {
  cv::Mat img(540, 720, CV_8UC1, cv::Scalar(20));
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 4; ++j) {
      const int x0 = 70 + 140 * i, y0 = 60 + 120 * j;
      cv::rectangle(img, cv::Rect(x0, y0, 40, 40), cv::Scalar(220), cv::FILLED);
      for (int c = 0; c < 4; ++c) {
        corners->emplace_back(x0 - 0.5 + ((c & 1) ? 40 : 0), y0 - 0.5 + ((c & 2) ? 40 : 0));
      }
    }
  }
  return img;
}

double nearest(const std::vector<Eigen::Vector2d>& set, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const auto& q : set) best = std::min(best, (q - p).norm());
  return best;
}

}  // namespace

TEST(VisionDetector, FindsTheKnownCornersAndNothingElse) {
  std::vector<Eigen::Vector2d> corners;
  ImagePyramid pyr;
  pyr.build(squaresImage(&corners), 4);
  const std::vector<FeatureCandidate> cands = detectCandidates(pyr);
  ASSERT_FALSE(cands.empty());
  std::vector<Eigen::Vector2d> found;
  for (const FeatureCandidate& c : cands) {
    EXPECT_LT(nearest(corners, c.pixel), 8.0) << "spurious candidate at " << c.pixel.transpose();
    EXPECT_GE(c.score, 5.0);
    EXPECT_TRUE(c.level == 1 || c.level == 2);
    EXPECT_TRUE(MultilevelPatch::fits(pyr, c.pixel, 2));
    found.push_back(c.pixel);
  }
  for (const auto& corner : corners) {
    EXPECT_LT(nearest(found, corner), 8.0) << "missed corner " << corner.transpose();
  }
}

TEST(VisionDetector, BucketingSpreadsPicksAndAvoidsExistingFeatures) {
  const rvio::test::BlobTexture tex(3, 720, 540, 3000);
  ImagePyramid pyr;
  pyr.build(tex.render(), 4);
  const std::vector<FeatureCandidate> cands = detectCandidates(pyr);
  ASSERT_GT(cands.size(), 200u);
  const std::vector<Eigen::Vector2d> existing = {{360, 270}, {100, 100}};
  const std::vector<int> picks = selectByBucketing(cands, existing, 12, {});
  ASSERT_EQ(picks.size(), 12u);
  for (size_t a = 0; a < picks.size(); ++a) {
    EXPECT_GT(nearest(existing, cands[picks[a]].pixel), 50.0);
    for (size_t b = 0; b < a; ++b) {
      EXPECT_GT((cands[picks[a]].pixel - cands[picks[b]].pixel).norm(), 50.0) << a << " " << b;
    }
  }
  // without bucketing the best 12 scores cluster: the spread is what bucketing adds
  std::vector<int> order(cands.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(
      order.begin(), order.end(), [&](int a, int b) { return cands[a].score > cands[b].score; });
  double min_top = 1e9;
  for (int a = 0; a < 12; ++a) {
    for (int b = 0; b < a; ++b) {
      min_top = std::min(min_top, (cands[order[a]].pixel - cands[order[b]].pixel).norm());
    }
  }
  EXPECT_LT(min_top, 50.0);
}

TEST(VisionDetector, BucketingPrefersHigherScoresAndStopsAtMaxNew) {
  std::vector<FeatureCandidate> c(3);
  c[0].pixel = {100, 100};
  c[0].score = 10;
  c[1].pixel = {500, 100};
  c[1].score = 40;
  c[2].pixel = {105, 100};  // next to c[0]
  c[2].score = 9;
  const std::vector<int> picks = selectByBucketing(c, {}, 3, {});
  ASSERT_EQ(picks.size(), 2u);  // c[2] is demoted to bucket 0 by c[0]
  EXPECT_EQ(picks[0], 1);
  EXPECT_EQ(picks[1], 0);
  EXPECT_EQ(selectByBucketing(c, {}, 1, {}).size(), 1u);
  EXPECT_TRUE(selectByBucketing(c, {}, 0, {}).empty());
  EXPECT_TRUE(selectByBucketing({}, {}, 5, {}).empty());
}

TEST(VisionDetector, BlackAndTinyImagesGiveNoFeatures) {
  ImagePyramid pyr;
  pyr.build(cv::Mat(540, 720, CV_8UC1, cv::Scalar(0)), 4);
  EXPECT_TRUE(detectFeatures(pyr, {}, 25).empty());
  pyr.build(cv::Mat(9, 7, CV_8UC1, cv::Scalar(3)), 4);
  EXPECT_TRUE(detectFeatures(pyr, {}, 25).empty());
  EXPECT_TRUE(detectFeatures(ImagePyramid(), {}, 25).empty());
}

TEST(VisionDetector, ValidRadiusLimitsCandidates) {
  const rvio::test::BlobTexture tex(5, 720, 540, 3000);
  ImagePyramid pyr;
  pyr.build(tex.render(), 4);
  DetectorOptions opt;
  opt.valid_radius_px = 150;
  const auto cands = detectCandidates(pyr, opt);
  ASSERT_FALSE(cands.empty());
  for (const auto& c : cands) EXPECT_LE((c.pixel - Eigen::Vector2d(359.5, 269.5)).norm(), 150.0);
}

// The per-cell pre-selection only drops candidates; each cell keeps at most max_per_cell.
TEST(VisionDetector, CellPreselectionKeepsASubsetPerCell) {
  const rvio::test::BlobTexture tex(9, 720, 540, 3000);
  ImagePyramid pyr;
  pyr.build(tex.render(), 4);
  DetectorOptions all;
  all.max_per_cell = 0;
  const auto full = detectCandidates(pyr, all);
  const auto culled = detectCandidates(pyr, {});
  ASSERT_GT(full.size(), culled.size());
  std::map<std::pair<int, int>, int> per_cell;
  for (const auto& c : culled) {
    ++per_cell[{static_cast<int>(c.pixel.x() / 32), static_cast<int>(c.pixel.y() / 32)}];
    bool found = false;
    for (const auto& f : full)
      found = found || ((f.pixel - c.pixel).norm() == 0 && f.score == c.score);
    EXPECT_TRUE(found);
  }
  for (const auto& [cell, n] : per_cell) EXPECT_LE(n, 4);
}

// The memoised candidates are detectCandidates' bits, computed once per pyramid and options
// (every option that detectCandidates reads is part of the key), shared by copies of the pyramid.
TEST(VisionDetector, SharedCandidatesAreDetectCandidatesComputedOncePerOptions) {
  const rvio::test::BlobTexture tex(11, 720, 540, 3000);
  ImagePyramid pyr;
  pyr.build(tex.render(), 4);
  auto expectSame = [](const std::vector<FeatureCandidate>& a,
                       const std::vector<FeatureCandidate>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].pixel, b[i].pixel);
      EXPECT_EQ(a[i].level, b[i].level);
      EXPECT_EQ(a[i].score, b[i].score);  // bitwise
    }
  };
  const DetectorOptions base;
  const std::vector<FeatureCandidate>& shared = sharedCandidates(pyr, base);
  ASSERT_FALSE(shared.empty());
  expectSame(shared, detectCandidates(pyr, base));
  EXPECT_EQ(&sharedCandidates(pyr, base), &shared);  // the memo, not a second scoring
  const ImagePyramid copy = pyr;
  EXPECT_EQ(&sharedCandidates(copy, base), &shared);

  std::vector<DetectorOptions> variants(10, base);
  variants[0].min_level = 0;
  variants[1].max_level = 1;
  variants[2].fast_threshold = 20;
  variants[3].patch_max_level = 3;
  variants[4].score_min_level = 2;
  variants[5].score_max_level = 1;
  variants[6].min_score = std::nextafter(base.min_score, 1e9);  // one ulp is another key
  variants[7].valid_radius_px = 200.0;
  variants[8].cell_size_px = 48.0;
  variants[9].max_per_cell = 1;
  for (const DetectorOptions& v : variants) {
    const std::vector<FeatureCandidate>& got = sharedCandidates(pyr, v);
    EXPECT_NE(&got, &shared);
    expectSame(got, detectCandidates(pyr, v));
  }
  // options that only bucketing reads share the entry
  DetectorOptions bucketing = base;
  bucketing.num_buckets = 7;
  bucketing.bucket_radius_px = 3.0;
  EXPECT_EQ(&sharedCandidates(pyr, bucketing), &shared);

  pyr.build(rvio::test::BlobTexture(12, 720, 540, 3000).render(), 4);  // a new memo
  expectSame(sharedCandidates(pyr, base), detectCandidates(pyr, base));
  expectSame(sharedCandidates(copy, base), shared);  // the copy keeps the old image's
  EXPECT_THROW(sharedCandidates(ImagePyramid(), base), std::out_of_range);
}
