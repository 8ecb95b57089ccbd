// Tests for estimator/src/vision/photometric.cpp: the photometric reduction (its derivative, its
// Gauss-Newton step, the prepared reference), the patch error and the discriminativeness test.
#include "rvio/estimator/vision/photometric.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rvio/estimator/vision/feature_detector.h"
#include "support/jacobian_check.h"
#include "vision_test_images.h"

using namespace rvio::estimator::vision;
using rvio::test::ShiftedScene;
using rvio::test::shiftedScene;

namespace {

const Eigen::Matrix2d kIdentity = Eigen::Matrix2d::Identity();

}  // namespace

// b_red(c + delta) ~= b_red(c) - A_red delta on ROVIO's levels 1-2, on the features of a smooth,
// low-contrast scene (Huber off: its weights would switch between the evaluations). The model is
// not exact: the central-difference gradients of the reference underestimate the slope of texture
// only a few pixels wide on level 2, and the 8-bit rounding adds slope noise (at most 5.7 % of
// |A_red| in an entry here), which the IEKF iterations absorb. A wrong sign, level scale 0.5^l or
// gain factor (0.8) fails.
TEST(VisionPhotometric, NumericDerivativeOfBRedIsMinusARed) {
  const Eigen::Vector2d shift(0.3, 0.2);
  const ShiftedScene s = shiftedScene(shift, 0.8, 10.0, true);
  EXPECT_GE(s.features.size(), 15u);
  PhotometricOptions opt;
  opt.use_huber = false;
  opt.min_level = 1;
  opt.max_level = 2;
  for (const DetectedFeature& f : s.features) {
    const Eigen::Vector2d c = f.pixel + shift + Eigen::Vector2d(0.15, -0.1);
    const PhotometricReduction r0 = reducePhotometric(s.cur, f.patch, c, kIdentity, opt);
    EXPECT_TRUE(r0.valid);
    EXPECT_JACOBIAN_NEAR(
        "d b_red / d c, feature at " + rvio::test::str(f.pixel),
        -r0.A_red,
        [&](const Eigen::Vector2d& p) {
          return reducePhotometric(s.cur, f.patch, p, kIdentity, opt).b_red;
        },
        c,
        0.09 * r0.A_red.norm(),
        0.05);
  }
}

// The first Gauss-Newton step A_red^-1 b_red points at the true match.
TEST(VisionPhotometric, ReducedSystemPredictsTheCorrection) {
  const Eigen::Vector2d shift(0.25, -0.3);
  const ShiftedScene s = shiftedScene(shift);
  for (const DetectedFeature& f : s.features) {
    const PhotometricReduction r = reducePhotometric(s.cur, f.patch, f.pixel, kIdentity);
    ASSERT_TRUE(r.valid);
    EXPECT_TRUE(r.A_red(1, 0) == 0.0 && r.A_red(0, 0) > 0 && r.A_red(1, 1) > 0);
    const Eigen::Vector2d delta = r.A_red.triangularView<Eigen::Upper>().solve(r.b_red);
    EXPECT_LT((delta - shift).norm(), 0.25 * shift.norm()) << delta.transpose();
  }
}

TEST(VisionPhotometric, PatchErrorIgnoresOffsetAndSeesMisalignment) {
  const ShiftedScene s = shiftedScene(Eigen::Vector2d::Zero(), 1.0, 20.0);
  for (const DetectedFeature& f : s.features) {
    const auto at_match = patchError(s.cur, f.patch, f.pixel, kIdentity, 1, 2);
    const auto off = patchError(s.cur, f.patch, f.pixel + Eigen::Vector2d(6, 0), kIdentity, 1, 2);
    ASSERT_TRUE(at_match && off);
    EXPECT_LT(*at_match, 1.5);
    EXPECT_GT(*off, 3.0 * *at_match + 2.0);
  }
}

TEST(VisionPhotometric, PatchErrorIsTheRmsOfTheMeanFreeDifferencesPerLevel) {
  // patchError samples only intensities (no Jacobian rows): check it against the definition,
  // the current patch sampled by MultilevelPatch with the same (non-trivial) warp.
  const ShiftedScene s = shiftedScene(Eigen::Vector2d(0.3, -0.2), 1.1, 5.0);
  Eigen::Matrix2d warp;
  warp << 1.05, 0.1, -0.08, 0.95;
  int checked = 0;
  for (const DetectedFeature& f : s.features) {
    const std::optional<double> e = patchError(s.cur, f.patch, f.pixel, warp, 1, 2);
    const MultilevelPatch cur = MultilevelPatch::extractLevels(s.cur, f.pixel, 1, 2, warp);
    if (!cur.isValidRange(1, 2)) continue;  // near the border: the bordered sample does not fit
    ASSERT_TRUE(e);
    ++checked;
    double sq = 0.0;
    for (int l = 1; l <= 2; ++l) {
      const Patch& a = cur.level(l);
      const Patch& b = f.patch.level(l);
      double mean_a = 0.0, mean_b = 0.0;
      for (int k = 0; k < kPatchArea; ++k) {
        mean_a += a.intensity[k];
        mean_b += b.intensity[k];
      }
      mean_a /= kPatchArea;
      mean_b /= kPatchArea;
      for (int k = 0; k < kPatchArea; ++k) {
        const double d = (a.intensity[k] - mean_a) - (b.intensity[k] - mean_b);
        sq += d * d;
      }
    }
    EXPECT_NEAR(*e, std::sqrt(sq / (2 * kPatchArea)), 1e-9);
  }
  EXPECT_GE(checked, 5);
}

TEST(VisionPhotometric, DiscriminativenessGivenTheMatchErrorEqualsTheFullTest) {
  const ShiftedScene s = shiftedScene(Eigen::Vector2d(0.4, 0.1));
  int discriminative = 0;
  for (const DetectedFeature& f : s.features) {
    for (double step : {0.05, 2.0, 5.0}) {
      const std::vector<Eigen::Vector2d> probes = {f.pixel + Eigen::Vector2d(step, 0),
                                                   f.pixel - Eigen::Vector2d(step, 0),
                                                   f.pixel + Eigen::Vector2d(0, step),
                                                   f.pixel - Eigen::Vector2d(0, step)};
      const bool full = isDiscriminative(s.cur, f.patch, f.pixel, kIdentity, probes, 1, 2);
      const std::optional<double> e = patchError(s.cur, f.patch, f.pixel, kIdentity, 1, 2);
      ASSERT_TRUE(e);
      EXPECT_EQ(isDiscriminativeGivenMatchError(s.cur, f.patch, *e, kIdentity, probes, 1, 2), full);
      discriminative += full ? 1 : 0;
    }
  }
  EXPECT_GT(discriminative, 0);
  EXPECT_LT(discriminative, 3 * static_cast<int>(s.features.size()));  // both outcomes occur
}

// The test stops once its answer is known; that answer is the count over every probe, for any
// min_count, ratio and probe order (probes off the image never count).
TEST(VisionPhotometric, DiscriminativenessIsTheCountOverAllProbes) {
  const ShiftedScene s = shiftedScene(Eigen::Vector2d(0.4, 0.1));
  int outcomes[2] = {0, 0};
  for (const DetectedFeature& f : s.features) {
    const std::vector<Eigen::Vector2d> probes = {f.pixel + Eigen::Vector2d(0.3, 0),
                                                 f.pixel - Eigen::Vector2d(2.0, 0),
                                                 Eigen::Vector2d(-100.0, 0.0),
                                                 f.pixel + Eigen::Vector2d(0, 0.5),
                                                 f.pixel - Eigen::Vector2d(0, 4.0),
                                                 f.pixel + Eigen::Vector2d(1.0, 1.0)};
    const double match = *patchError(s.cur, f.patch, f.pixel, kIdentity, 1, 2);
    for (double ratio : {0.5, 1.1, 2.0, 4.0}) {
      for (int min_count = 0; min_count <= 7; ++min_count) {
        DiscriminativenessOptions o;
        o.ratio = ratio;
        o.min_count = min_count;
        const double threshold = ratio * std::max(match, o.error_floor);
        int count = 0;
        for (const Eigen::Vector2d& p : probes) {
          const std::optional<double> e = patchError(s.cur, f.patch, p, kIdentity, 1, 2);
          count += e && *e > threshold ? 1 : 0;
        }
        const bool expected = count >= min_count;
        EXPECT_EQ(
            isDiscriminativeGivenMatchError(s.cur, f.patch, match, kIdentity, probes, 1, 2, o),
            expected)
            << ratio << " " << min_count;
        ++outcomes[expected];
      }
    }
  }
  EXPECT_GT(outcomes[0], 0);
  EXPECT_GT(outcomes[1], 0);
}

// A textured match is discriminative; on vertical stripes of period 8 px the probes one period
// away along x and the probes along y look exactly like the match.
TEST(VisionPhotometric, DiscriminativenessRejectsRepetitiveTexture) {
  const ShiftedScene s = shiftedScene(Eigen::Vector2d::Zero());
  const std::vector<Eigen::Vector2d> d = {{5, 0}, {-5, 0}, {0, 5}, {0, -5}};
  for (const DetectedFeature& f : s.features) {
    std::vector<Eigen::Vector2d> probes;
    for (const auto& o : d) probes.push_back(f.pixel + o);
    EXPECT_TRUE(isDiscriminative(s.cur, f.patch, f.pixel, kIdentity, probes, 1, 2));
  }
  cv::Mat stripes(200, 200, CV_8UC1);
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 200; ++x) {
      stripes.at<uchar>(y, x) = static_cast<uchar>(128 + 80 * std::sin(2 * M_PI * x / 16.0));
    }
  }
  ImagePyramid pyr;
  pyr.build(stripes, 4);
  const Eigen::Vector2d c(100, 100);
  const MultilevelPatch p = MultilevelPatch::extract(pyr, c, 2);
  const std::vector<Eigen::Vector2d> probes = {c + Eigen::Vector2d(16, 0),
                                               c - Eigen::Vector2d(16, 0),
                                               c + Eigen::Vector2d(0, 5),
                                               c - Eigen::Vector2d(0, 5)};
  EXPECT_FALSE(isDiscriminative(pyr, p, c, kIdentity, probes, 1, 2));
}

namespace {

/// The same bits: the same call on the same input.
void expectSameBits(const PhotometricReduction& a, const PhotometricReduction& b) {
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.A_red, b.A_red);
  EXPECT_EQ(a.b_red, b.b_red);
  EXPECT_EQ(a.rms_error, b.rms_error);
  EXPECT_EQ(a.gain, b.gain);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.num_rows, b.num_rows);
}

/// The same reduction up to the order of its sums over the n rows. Every output goes through
/// three chained n-term sums (the means; the variance and covariance; the normal equations), so
/// 16 ulps x n of its magnitude: |A_red| for A_red; for b_red = R⁻ᵀ Aᵀ e, whose sums are bounded
/// by |A_red| √n RMS (Cauchy-Schwarz), √n RMS; |gain| (at least 1) for the gain; an intensity
/// (255 x the gain) for the offset and the RMS error.
void expectSameReduction(const PhotometricReduction& a, const PhotometricReduction& b) {
  ASSERT_EQ(a.valid, b.valid);
  ASSERT_EQ(a.num_rows, b.num_rows);
  const auto tol = [n = b.num_rows](double magnitude) {
    return rvio::test::reorderingTolerance(n, magnitude, 16.0);
  };
  const double gain = std::max(1.0, std::abs(b.gain)), intensity = 255.0 * gain;
  EXPECT_MATRIX_NEAR("A_red", a.A_red, b.A_red, tol(b.A_red.cwiseAbs().maxCoeff()));
  EXPECT_MATRIX_NEAR("b_red", a.b_red, b.b_red, tol(std::sqrt(b.num_rows) * b.rms_error));
  EXPECT_NEAR(a.gain, b.gain, tol(gain));
  EXPECT_NEAR(a.offset, b.offset, tol(intensity));
  EXPECT_NEAR(a.rms_error, b.rms_error, tol(intensity));
}

}  // namespace

// One prepared reference serves every iteration: at any pixel, on any pyramid, its reduction is
// that of a reference prepared on exactly the levels that could be sampled there (the prepared
// sums when all could, the sums of the sampled levels' rows when some left the image), to the
// rounding of those sums; and the same call again gives the same bits.
TEST(VisionPhotometric, PreparedReferenceMatchesAReferenceOfTheLevelsSampled) {
  const ShiftedScene s = shiftedScene({0.8, -0.4}, 1.2, 5.0);
  const Eigen::Vector2d centre(180.0, 140.0);
  const MultilevelPatch patch = MultilevelPatch::extract(s.ref, centre, 3);
  ASSERT_TRUE(patch.isValidRange(0, 3));
  const Eigen::Matrix2d warp = (Eigen::Matrix2d() << 1.05, 0.1, -0.08, 0.97).finished();
  PhotometricOptions opt;
  opt.huber_threshold = 4.0;  // some rows weighted
  const PhotometricReference all(patch, warp, 0, 3);
  const PhotometricReference fine(patch, warp, 0, 2);
  const PhotometricReference finest(patch, warp, 0, 1);
  // level 3 (8 level-0 px per pixel) leaves the image at x = 20, level 2 at x = 12
  const PhotometricReduction inside = reducePhotometric(s.cur, all, centre, opt);
  const PhotometricReduction near = reducePhotometric(s.cur, all, {20.0, 140.0}, opt);
  const PhotometricReduction nearer = reducePhotometric(s.cur, all, {12.0, 140.0}, opt);
  ASSERT_TRUE(inside.valid);
  ASSERT_TRUE(near.valid);
  ASSERT_TRUE(nearer.valid);
  EXPECT_EQ(inside.num_rows, 4 * kPatchArea);
  EXPECT_EQ(near.num_rows, 3 * kPatchArea);
  EXPECT_EQ(nearer.num_rows, 2 * kPatchArea);
  expectSameReduction(near, reducePhotometric(s.cur, fine, {20.0, 140.0}, opt));
  expectSameReduction(nearer, reducePhotometric(s.cur, finest, {12.0, 140.0}, opt));
  // stateless: the same bits again after other pixels; the one-shot form is the same reduction
  expectSameBits(reducePhotometric(s.cur, all, centre, opt), inside);
  opt.min_level = 0;
  opt.max_level = 3;
  expectSameReduction(reducePhotometric(s.cur, patch, centre, warp, opt), inside);
  // a current pyramid with fewer levels uses the ones it has
  ImagePyramid two;
  two.build(s.cur.level(0), 2);
  expectSameReduction(reducePhotometric(two, all, centre, opt),
                      reducePhotometric(two, finest, centre, opt));
  EXPECT_FALSE(reducePhotometric(s.cur, all, {2.0, 140.0}, opt).valid);  // no level fits
  const PhotometricReference singular(patch, Eigen::Matrix2d::Zero(), 0, 3);
  EXPECT_FALSE(reducePhotometric(s.cur, singular, centre, opt).valid);
}
