#include <gtest/gtest.h>

#include "rvio/estimator/vision/feature_detector.h"
#include "rvio/estimator/vision/patch_alignment.h"
#include "rvio/estimator/vision/photometric.h"
#include "vision_test_images.h"

using namespace rvio::estimator::vision;

namespace {
const Eigen::Matrix2d kIdentity = Eigen::Matrix2d::Identity();
}

// Black current image, flat reference, pixels off the image or NaN, singular warps: every call
// returns an invalid / non-converged result and never a NaN.
TEST(VisionRobustness, DegenerateInputsAreInvalidNotNan) {
  const rvio::test::BlobTexture tex(11, 320, 240);
  ImagePyramid textured, black;
  textured.build(tex.render(), 4);
  black.build(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), 4);
  const auto feats = detectFeatures(textured, {}, 5);
  ASSERT_FALSE(feats.empty());
  const MultilevelPatch& ref = feats[0].patch;
  const Eigen::Vector2d c = feats[0].pixel;

  // black current image: the fit degenerates to the clamped gain; a result, but a bad match
  const PhotometricReduction on_black = reducePhotometric(black, ref, c, kIdentity);
  EXPECT_TRUE(on_black.A_red.allFinite() && on_black.b_red.allFinite());
  EXPECT_GT(*patchError(black, ref, c, kIdentity, 1, 2), 10.0);
  const AlignmentResult a = alignPatch(black, ref, c, kIdentity);
  EXPECT_TRUE(a.pixel.allFinite());

  // flat reference (extracted from the black image)
  const MultilevelPatch flat = MultilevelPatch::extract(black, c, 2);
  EXPECT_FALSE(reducePhotometric(textured, flat, c, kIdentity).valid);
  EXPECT_FALSE(alignPatch(textured, flat, c, kIdentity).converged);

  // outside, NaN, singular warp, empty pyramid
  EXPECT_FALSE(reducePhotometric(textured, ref, Eigen::Vector2d(-50, 10), kIdentity).valid);
  EXPECT_FALSE(reducePhotometric(textured, ref, Eigen::Vector2d(NAN, 10), kIdentity).valid);
  EXPECT_FALSE(reducePhotometric(textured, ref, c, Eigen::Matrix2d::Zero()).valid);
  EXPECT_FALSE(reducePhotometric(ImagePyramid(), ref, c, kIdentity).valid);
  EXPECT_FALSE(patchError(textured, ref, Eigen::Vector2d(1e12, 0), kIdentity, 1, 2).has_value());
  EXPECT_FALSE(alignPatch(textured, ref, Eigen::Vector2d(-50, 10), kIdentity).converged);
  EXPECT_FALSE(isDiscriminative(textured, ref, Eigen::Vector2d(-50, 10), kIdentity, {c}, 1, 2));
  EXPECT_FALSE(reducePhotometric(textured, MultilevelPatch(), c, kIdentity).valid);
}

// An image of a different size than the reference's is just another image: no crash, and the
// reduction is invalid where the patch does not fit.
TEST(VisionRobustness, SmallerCurrentImage) {
  const rvio::test::BlobTexture tex(12, 320, 240);
  ImagePyramid big, small;
  big.build(tex.render(), 4);
  small.build(cv::Mat(20, 20, CV_8UC1, cv::Scalar(90)), 4);
  const auto feats = detectFeatures(big, {}, 3);
  ASSERT_FALSE(feats.empty());
  EXPECT_FALSE(reducePhotometric(small, feats[0].patch, feats[0].pixel, kIdentity).valid);
}
