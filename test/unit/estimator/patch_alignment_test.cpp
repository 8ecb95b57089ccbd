// Tests for estimator/src/vision/patch_alignment.cpp: the coarse-to-fine patch alignment recovers
// shifts, ignores brightness changes and undoes a warp; the seeds span the uncertainty.
#include "rvio/estimator/vision/patch_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vision_test_images.h"

using namespace rvio::estimator::vision;
using rvio::test::ShiftedScene;
using rvio::test::shiftedScene;

namespace {

const Eigen::Matrix2d kIdentity = Eigen::Matrix2d::Identity();

// ROVIO's levels 1-2 on a texture quantised to 8 bits: RMS error below 0.05 px, none above 0.1.
void expectRecovered(const Eigen::Vector2d& shift) {
  const ShiftedScene s = shiftedScene(shift);
  ASSERT_GE(s.features.size(), 15u);
  double sq = 0.0;
  for (const DetectedFeature& f : s.features) {
    const AlignmentResult r = alignPatch(s.cur, f.patch, f.pixel, kIdentity);
    ASSERT_TRUE(r.converged) << f.pixel.transpose();
    const double err = (r.pixel - (f.pixel + shift)).norm();
    EXPECT_LT(err, 0.1) << f.pixel.transpose();
    EXPECT_LT(r.reduction.rms_error, 3.0);
    sq += err * err;
  }
  EXPECT_LT(std::sqrt(sq / s.features.size()), 0.05);
}

}  // namespace

TEST(VisionAlignment, RecoversSubPixelShift) { expectRecovered({0.37, -0.61}); }

TEST(VisionAlignment, RecoversShiftOfSeveralPixelsCoarseToFine) { expectRecovered({2.6, -1.9}); }

// Gain and offset change the intensities, not where the patch is.
TEST(VisionAlignment, BrightnessChangeDoesNotMoveTheEstimate) {
  const Eigen::Vector2d shift(-0.42, 0.28);
  const ShiftedScene plain = shiftedScene(shift);
  const ShiftedScene lit = shiftedScene(shift, 0.7, 25.0);
  ASSERT_EQ(plain.features.size(), lit.features.size());
  for (size_t i = 0; i < plain.features.size(); ++i) {
    const DetectedFeature& f = plain.features[i];
    const AlignmentResult a = alignPatch(plain.cur, f.patch, f.pixel, kIdentity);
    const AlignmentResult b = alignPatch(lit.cur, f.patch, f.pixel, kIdentity);
    ASSERT_TRUE(a.converged && b.converged);
    EXPECT_LT((b.pixel - (f.pixel + shift)).norm(), 0.1);
    EXPECT_LT((b.pixel - a.pixel).norm(), 0.05);
    EXPECT_NEAR(b.reduction.gain, 0.7, 0.03);
  }
}

// A warp that scales the reference by 1.2 is undone by passing that warp.
TEST(VisionAlignment, WarpedAlignment) {
  const rvio::test::BlobTexture tex(7, 360, 280);
  ImagePyramid ref, cur;
  ref.build(tex.render(), 4);
  // zoom the texture by 1.2 about (180, 140): render with blobs moved, sizes unchanged is not a
  // zoom, so use cv::warpAffine of the rendered image instead
  cv::Mat zoomed;
  cv::Mat m = (cv::Mat_<double>(2, 3) << 1.2, 0, 180 - 1.2 * 180, 0, 1.2, 140 - 1.2 * 140);
  cv::warpAffine(tex.render(), zoomed, m, cv::Size(360, 280), cv::INTER_CUBIC);
  cur.build(zoomed, 4);
  DetectorOptions opt;
  opt.bucket_radius_px = 30.0;
  const std::vector<DetectedFeature> feats = detectFeatures(ref, {}, 30, opt);
  const Eigen::Matrix2d warp = 1.2 * kIdentity;
  int ok = 0, total = 0;
  for (const DetectedFeature& f : feats) {
    const Eigen::Vector2d truth =
        Eigen::Vector2d(180, 140) + 1.2 * (f.pixel - Eigen::Vector2d(180, 140));
    if ((truth - Eigen::Vector2d(180, 140)).norm() > 100) continue;
    ++total;
    const AlignmentResult r = alignPatch(cur, f.patch, truth + Eigen::Vector2d(0.6, -0.4), warp);
    if (r.converged && (r.pixel - truth).norm() < 0.15) ++ok;
  }
  ASSERT_GE(total, 5);
  EXPECT_GE(ok, total - 1);
}

TEST(VisionAlignment, SeedsSpanTheLongAxesOfTheUncertainty) {
  const Eigen::Vector2d c(100, 50);
  // 2-sigma: 6 px and 4 px: one seed is enough
  EXPECT_EQ(alignmentSeeds(c, Eigen::Vector2d(9, 4).asDiagonal()).size(), 1u);
  // 2-sigma 30 px along x only: 3 seeds at -30, 0, +30 on x
  const auto line = alignmentSeeds(c, Eigen::Vector2d(225, 4).asDiagonal());
  ASSERT_EQ(line.size(), 3u);
  EXPECT_EQ(line[0], c);
  EXPECT_NEAR(std::abs((line[1] - c).x()), 30.0, 1e-9);
  EXPECT_NEAR((line[1] + line[2] - 2 * c).norm(), 0.0, 1e-9);
  // both axes wide, rotated 45 deg: a 3x3 grid, 2 per axis, centre first
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(M_PI / 4).toRotationMatrix();
  const auto grid = alignmentSeeds(c, r * Eigen::Vector2d(400, 100).asDiagonal() * r.transpose());
  ASSERT_EQ(grid.size(), 9u);
  double max_dist = 0;
  for (const auto& s : grid) max_dist = std::max(max_dist, (s - c).norm());
  EXPECT_NEAR(max_dist, std::hypot(40.0, 20.0), 1e-9);
  EXPECT_EQ(alignmentSeeds(c, Eigen::Matrix2d::Constant(NAN)).size(), 1u);
}
