#include "rvio/estimator/vision/photometric.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "sampling.h"

namespace rvio::estimator::vision {
namespace {

/// The stacked intensities of one patch error: reference P, current I.
struct Rows {
  int n = 0;
  float ref[PhotometricReference::kMaxRows];
  float cur[PhotometricReference::kMaxRows];
};

/// Fills `rows` with the usable levels in [min_level, max_level].
void collectRows(const ImagePyramid& current,
                 const MultilevelPatch& reference,
                 const Eigen::Vector2d& pixel0,
                 const Eigen::Matrix2d& warp,
                 int min_level,
                 int max_level,
                 Rows& rows) {
  rows.n = 0;
  if (!pixel0.allFinite() || current.empty()) return;
  const Eigen::Matrix2d w_inv_t = warp.inverse().transpose();
  if (!w_inv_t.allFinite()) return;
  const int last = std::min({max_level, current.numLevels() - 1, reference.numLevels() - 1});
  for (int l = std::max(min_level, 0); l <= last; ++l) {
    if (!reference.isValid(l)) continue;
    float* cur = rows.cur + rows.n;
    if (!detail::sampleGrid(current.level(l), current.toLevel(pixel0, l), warp, kPatchSize, cur)) {
      continue;
    }
    const Patch& p = reference.level(l);
    std::copy(p.intensity.begin(), p.intensity.end(), rows.ref + rows.n);
    rows.n += kPatchArea;
  }
}

}  // namespace

void PhotometricReference::Sums::compute(const float* ref,
                                         const double* jx,
                                         const double* jy,
                                         int rows) {
  n = rows;
  if (n == 0) return;
  mean_p = 0.0;
  for (int k = 0; k < n; ++k) mean_p += ref[k];
  mean_p /= n;
  var_p = 0.0;
  for (int k = 0; k < n; ++k) {
    const double dp = ref[k] - mean_p;
    var_p += dp * dp;
  }
  mean_jx = 0.0, mean_jy = 0.0, pj_x = 0.0, pj_y = 0.0;
  for (int k = 0; k < n; ++k) {
    mean_jx += jx[k];
    mean_jy += jy[k];
    const double dp = ref[k] - mean_p;
    pj_x += dp * jx[k];
    pj_y += dp * jy[k];
  }
  mean_jx /= n;
  mean_jy /= n;
}

PhotometricReference::PhotometricReference(const MultilevelPatch& reference,
                                           const Eigen::Matrix2d& warp,
                                           int min_level,
                                           int max_level)
    : warp_(warp) {
  const Eigen::Matrix2d w_inv_t = warp.inverse().transpose();
  usable_ = w_inv_t.allFinite();
  if (!usable_) return;
  const int last = std::min(max_level, reference.numLevels() - 1);
  for (int l = std::max(min_level, 0); l <= last; ++l) {
    if (!reference.isValid(l)) continue;
    const Patch& p = reference.level(l);
    const double s = ImagePyramid::scale(l);
    const int first = kPatchArea * num_levels_;
    for (int k = 0; k < kPatchArea; ++k) {
      const int r = first + k;
      ref_[r] = p.intensity[k];
      // image-coordinate gradient W^-T g, per level-0 pixel
      jx_[r] = s * (w_inv_t(0, 0) * p.dx[k] + w_inv_t(0, 1) * p.dy[k]);
      jy_[r] = s * (w_inv_t(1, 0) * p.dx[k] + w_inv_t(1, 1) * p.dy[k]);
    }
    levels_[num_levels_++] = l;
  }
  all_.compute(ref_, jx_, jy_, kPatchArea * num_levels_);
}

PhotometricReduction reducePhotometric(const ImagePyramid& current,
                                       const MultilevelPatch& reference,
                                       const Eigen::Vector2d& pixel0,
                                       const Eigen::Matrix2d& warp,
                                       const PhotometricOptions& options) {
  return reducePhotometric(
      current,
      PhotometricReference(reference, warp, options.min_level, options.max_level),
      pixel0,
      options);
}

PhotometricReduction reducePhotometric(const ImagePyramid& current,
                                       const PhotometricReference& reference,
                                       const Eigen::Vector2d& pixel0,
                                       const PhotometricOptions& options) {
  using R = PhotometricReference;
  PhotometricReduction out;
  if (!pixel0.allFinite() || current.empty() || !reference.usable_) return out;
  // the current image's rows; levels whose samples leave it are skipped
  float cur[R::kMaxRows];
  bool used[kMaxPyramidLevels];
  int n = 0;
  for (int i = 0; i < reference.num_levels_; ++i) {
    const int l = reference.levels_[i];
    used[i] =
        l < current.numLevels() &&
        detail::sampleGrid(
            current.level(l), current.toLevel(pixel0, l), reference.warp_, kPatchSize, cur + n);
    if (used[i]) n += kPatchArea;
  }
  if (n == 0) return out;
  // every level used: the prepared rows and sums; else those of the levels used
  const float* ref = reference.ref_;
  const double* jx = reference.jx_;
  const double* jy = reference.jy_;
  const R::Sums* sums = &reference.all_;
  float sub_ref[R::kMaxRows];
  double sub_jx[R::kMaxRows], sub_jy[R::kMaxRows];
  R::Sums sub;
  if (n != reference.all_.n) {
    int at = 0;
    for (int i = 0; i < reference.num_levels_; ++i) {
      if (!used[i]) continue;
      const int first = kPatchArea * i;
      std::copy(ref + first, ref + first + kPatchArea, sub_ref + at);
      std::copy(jx + first, jx + first + kPatchArea, sub_jx + at);
      std::copy(jy + first, jy + first + kPatchArea, sub_jy + at);
      at += kPatchArea;
    }
    sub.compute(sub_ref, sub_jx, sub_jy, n);
    ref = sub_ref;
    jx = sub_jx;
    jy = sub_jy;
    sums = &sub;
  }
  const double mean_p = sums->mean_p, var_p = sums->var_p;

  // brightness fit I ~ a P + b (least squares), a clamped from below
  double mean_i = 0.0;
  for (int k = 0; k < n; ++k) mean_i += cur[k];
  mean_i /= n;
  double cov_pi = 0.0;
  for (int k = 0; k < n; ++k) {
    const double dp = ref[k] - mean_p;
    cov_pi += dp * (cur[k] - mean_i);
  }
  if (var_p < 1e-6 * n) return out;  // flat reference: no gain observable, no gradient either
  double a = cov_pi / var_p;
  const bool gain_free = a >= options.min_gain;
  if (!gain_free) a = options.min_gain;
  const double b = mean_i - a * mean_p;

  // Jacobian a * grad, projected orthogonally to the fitted directions {1, P - mean P}
  const double mean_jx = sums->mean_jx, mean_jy = sums->mean_jy;
  const double beta_x = gain_free ? sums->pj_x / var_p : 0.0;
  const double beta_y = gain_free ? sums->pj_y / var_p : 0.0;

  // weighted normal equations of A = -J:  M = A^T A, g = A^T e
  double m00 = 0.0, m01 = 0.0, m11 = 0.0, g0 = 0.0, g1 = 0.0, sq = 0.0;
  for (int k = 0; k < n; ++k) {
    const double e = cur[k] - a * ref[k] - b;
    sq += e * e;
    const double dp = ref[k] - mean_p;
    const double ax = -a * (jx[k] - mean_jx - beta_x * dp);
    const double ay = -a * (jy[k] - mean_jy - beta_y * dp);
    double w = 1.0;
    if (options.use_huber && std::abs(e) > options.huber_threshold) {
      w = options.huber_threshold / std::abs(e);
    }
    m00 += w * ax * ax;
    m01 += w * ax * ay;
    m11 += w * ay * ay;
    g0 += w * ax * e;
    g1 += w * ay * e;
  }
  out.rms_error = std::sqrt(sq / n);
  out.gain = a;
  out.offset = b;
  out.num_rows = n;

  // R = chol(A^T A) upper (= QR's R), b_red = R^-T A^T e (= Q^T e)
  if (!(m00 > 0.0)) return out;
  const double r00 = std::sqrt(m00);
  const double r01 = m01 / r00;
  const double r11_sq = m11 - r01 * r01;
  if (!(r11_sq > 1e-12 * (m00 + m11))) return out;
  const double r11 = std::sqrt(r11_sq);
  out.A_red << r00, r01, 0.0, r11;
  out.b_red.x() = g0 / r00;
  out.b_red.y() = (g1 - r01 * out.b_red.x()) / r11;
  out.valid = out.A_red.allFinite() && out.b_red.allFinite();
  return out;
}

std::optional<double> patchError(const ImagePyramid& current,
                                 const MultilevelPatch& reference,
                                 const Eigen::Vector2d& pixel0,
                                 const Eigen::Matrix2d& warp,
                                 int min_level,
                                 int max_level) {
  Rows rows;
  collectRows(current, reference, pixel0, warp, min_level, max_level, rows);
  if (rows.n == 0) return std::nullopt;
  double sq = 0.0;
  for (int start = 0; start < rows.n; start += kPatchArea) {
    double mean_p = 0.0, mean_i = 0.0;
    for (int k = start; k < start + kPatchArea; ++k) {
      mean_p += rows.ref[k];
      mean_i += rows.cur[k];
    }
    mean_p /= kPatchArea;
    mean_i /= kPatchArea;
    for (int k = start; k < start + kPatchArea; ++k) {
      const double d = (rows.cur[k] - mean_i) - (rows.ref[k] - mean_p);
      sq += d * d;
    }
  }
  return std::sqrt(sq / rows.n);
}

bool isDiscriminative(const ImagePyramid& current,
                      const MultilevelPatch& reference,
                      const Eigen::Vector2d& pixel0,
                      const Eigen::Matrix2d& warp,
                      const std::vector<Eigen::Vector2d>& probes,
                      int min_level,
                      int max_level,
                      const DiscriminativenessOptions& options) {
  const std::optional<double> match =
      patchError(current, reference, pixel0, warp, min_level, max_level);
  if (!match) return false;
  return isDiscriminativeGivenMatchError(
      current, reference, *match, warp, probes, min_level, max_level, options);
}

bool isDiscriminativeGivenMatchError(const ImagePyramid& current,
                                     const MultilevelPatch& reference,
                                     double match_error,
                                     const Eigen::Matrix2d& warp,
                                     const std::vector<Eigen::Vector2d>& probes,
                                     int min_level,
                                     int max_level,
                                     const DiscriminativenessOptions& options) {
  const double threshold = options.ratio * std::max(match_error, options.error_floor);
  // stops as soon as the answer is known: min_count reached, or out of reach
  int count = 0;
  int left = static_cast<int>(probes.size());
  for (const Eigen::Vector2d& probe : probes) {
    if (count >= options.min_count || count + left < options.min_count) break;
    --left;
    const std::optional<double> e =
        patchError(current, reference, probe, warp, min_level, max_level);
    if (e && *e > threshold) ++count;
  }
  return count >= options.min_count;
}

}  // namespace rvio::estimator::vision
