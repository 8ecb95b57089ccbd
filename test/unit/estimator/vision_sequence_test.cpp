// A camera flying towards a textured wall: the features of the first frame are re-found in every
// later frame by the patch alignment, with the affine warp the motion induces, and never drift
// (the reference patches stay those of frame 0).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "rvio/estimator/vision/feature_detector.h"
#include "rvio/estimator/vision/patch_alignment.h"
#include "vision_test_images.h"

using namespace rvio::estimator::vision;

namespace {

// The wall texture, 1 texel = 1 cm, and the image of it from distance z at lateral offset x:
// pixel = f (X - x) / z + c with X the texel position in metres (homography of a fronto-parallel
// plane: a scale f/z and a shift).
struct Wall {
  cv::Mat texture;  // 1200 x 1000 texels
  double f = 250.0, cx = 159.5, cy = 119.5;

  // texel (1 cm) -> pixel, for camera at (x, 0, -z) looking at the wall
  Eigen::Vector2d pixelOf(const Eigen::Vector2d& texel, double x, double z) const {
    const Eigen::Vector2d centre(0.5 * (texture.cols - 1), 0.5 * (texture.rows - 1));
    const Eigen::Vector2d p_m = (texel - centre) * 0.01 - Eigen::Vector2d(x, 0.0);
    return Eigen::Vector2d(cx, cy) + f / z * p_m;
  }
  cv::Mat render(double x, double z) const {
    const double s = f / z * 0.01;  // pixels per texel
    const Eigen::Vector2d o = pixelOf(Eigen::Vector2d::Zero(), x, z);
    const cv::Mat m = (cv::Mat_<double>(2, 3) << s, 0, o.x(), 0, s, o.y());
    cv::Mat out;
    cv::warpAffine(texture, out, m, cv::Size(320, 240), cv::INTER_AREA, cv::BORDER_REFLECT);
    return out;
  }
};

}  // namespace

TEST(VisionSequence, FeaturesStayLockedWhileApproachingAWall) {
  Wall wall;
  wall.texture = rvio::test::BlobTexture(21, 1200, 1000, 4000, 6.0, 16.0).render();
  const double z0 = 6.0;
  ImagePyramid first;
  first.build(wall.render(0.0, z0), 4);
  DetectorOptions dopt;
  dopt.bucket_radius_px = 40.0;
  const std::vector<DetectedFeature> feats = detectFeatures(first, {}, 20, dopt);
  ASSERT_GE(feats.size(), 12u);
  // texel of every feature (inverse of pixelOf at frame 0)
  std::vector<Eigen::Vector2d> texels;
  const Eigen::Vector2d centre(0.5 * (wall.texture.cols - 1), 0.5 * (wall.texture.rows - 1));
  for (const auto& f : feats) {
    texels.push_back(centre + ((f.pixel - Eigen::Vector2d(wall.cx, wall.cy)) * z0 / wall.f) / 0.01);
  }

  int frames_checked = 0;
  double worst_warped = 0.0;
  int identity_failures = 0, identity_total = 0;
  for (int k = 1; k <= 12; ++k) {
    const double x = 0.02 * k, z = z0 - 0.15 * k;  // 1.43x closer at the end
    ImagePyramid cur;
    cur.build(wall.render(x, z), 4);
    const Eigen::Matrix2d warp = (z0 / z) * Eigen::Matrix2d::Identity();
    for (size_t i = 0; i < feats.size(); ++i) {
      const Eigen::Vector2d truth = wall.pixelOf(texels[i], x, z);
      if (!MultilevelPatch::fits(cur, truth, 2, warp)) continue;
      const Eigen::Vector2d seed = truth + Eigen::Vector2d(0.8, -0.6);
      const AlignmentResult r = alignPatch(cur, feats[i].patch, seed, warp);
      ASSERT_TRUE(r.converged) << "frame " << k << " feature " << i;
      worst_warped = std::max(worst_warped, (r.pixel - truth).norm());
      const AlignmentResult plain =
          alignPatch(cur, feats[i].patch, seed, Eigen::Matrix2d::Identity());
      ++identity_total;
      if (!plain.converged || (plain.pixel - truth).norm() > 0.2) ++identity_failures;
    }
    ++frames_checked;
  }
  EXPECT_EQ(frames_checked, 12);
  EXPECT_LT(worst_warped, 0.2);
  // without the warp the scale change breaks the match: the warp is what keeps it
  EXPECT_GT(identity_failures, identity_total / 2);
}
