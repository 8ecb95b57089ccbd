// The photometric residual of a multilevel patch, reduced (QR) to a 2-D innovation.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rvio/estimator/vision/image_pyramid.h"
#include "rvio/estimator/vision/patch.h"

namespace rvio::estimator::vision {

struct PhotometricOptions {
  int min_level = 1;              ///< finest level used (ROVIO's endLevel; level 0 unused)
  int max_level = 2;              ///< coarsest level used (ROVIO's startLevel)
  double min_gain = 0.5;          ///< the brightness gain a is clamped to >= this
  bool use_huber = true;          ///< Huber reweighting of the per-pixel residuals
  double huber_threshold = 10.0;  ///< intensity units
};

/// The reduced photometric measurement of one feature at one linearisation point.
///
/// For every pixel k of every used level l (reference patch P, its gradients g_k in patch
/// coordinates, the current image I sampled at c_l + W d_k):
///   e_k = I_k - (a P_k + b),   (a, b) = least-squares brightness fit over all rows, a >= min_gain.
/// Its derivative with respect to the level-0 pixel c is approximated from the reference:
///   de_k/dc = J_k = (1 - Pi) [0.5^l a W^-T g_k]^T,
/// where (1 - Pi) projects out the brightness fit (the chain terms through a and b). Rows are
/// Huber-weighted (sqrt w_k), stacked into A = -J (N x 2) and e (N), and reduced:
///   A = Q R,  A_red = R (2x2 upper triangular, positive diagonal),  b_red = Q^T e.
/// SIGN: d b_red / d c = -A_red, i.e. for a small level-0 pixel shift delta
///   b_red(c + delta) ~= b_red(c) - A_red delta,
/// so the pixel correction is delta = A_red^-1 b_red (what Gauss-Newton alignment adds to c), and
/// a filter with innovation y = b_red uses H = -A_red J_pix J_feat. A_red is computed as the
/// Cholesky factor of A^T A (equal to QR's R); any other QR (e.g. column-pivoted) differs only by
/// a 2x2 rotation applied to both A_red and b_red, which an isotropic noise (400 I) ignores.
struct PhotometricReduction {
  Eigen::Matrix2d A_red = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b_red = Eigen::Vector2d::Zero();
  double rms_error = 0.0;  ///< RMS of the unweighted e_k (intensity units)
  double gain = 1.0;       ///< a (after clamping)
  double offset = 0.0;     ///< b
  int num_rows = 0;        ///< N = used levels x kPatchArea
  bool valid = false;      ///< false: no usable level, flat reference, or singular A
};

/// The reference side of reducePhotometric for one patch, warp and level range: the rows P_k and
/// 0.5^l W^-T g_k of the valid levels and their sums (means of P and of the gradient, variance of
/// P, gradient-P covariance). An update's iterations and seeds then sample only the current image.
class PhotometricReference {
 public:
  static constexpr int kMaxRows = kMaxPyramidLevels * kPatchArea;

  PhotometricReference(const MultilevelPatch& reference,
                       const Eigen::Matrix2d& warp,
                       int min_level,
                       int max_level);

 private:
  friend PhotometricReduction reducePhotometric(const ImagePyramid&,
                                                const PhotometricReference&,
                                                const Eigen::Vector2d&,
                                                const PhotometricOptions&);
  struct Sums {
    int n = 0;
    double mean_p = 0.0, var_p = 0.0, mean_jx = 0.0, mean_jy = 0.0, pj_x = 0.0, pj_y = 0.0;
    void compute(const float* ref, const double* jx, const double* jy, int rows);
  };
  Eigen::Matrix2d warp_;
  bool usable_ = false;  ///< W invertible
  int num_levels_ = 0;
  int levels_[kMaxPyramidLevels] = {};  ///< the valid levels, ascending; rows in this order
  float ref_[kMaxRows];
  double jx_[kMaxRows];
  double jy_[kMaxRows];
  Sums all_;  ///< over every level's rows
};

/// Computes the reduction at the level-0 pixel `pixel0` with warp `warp` (reference patch
/// coordinates -> current image). Levels in [min_level, max_level] whose reference patch is
/// invalid or whose samples leave the current image are skipped. Never throws.
PhotometricReduction reducePhotometric(const ImagePyramid& current,
                                       const MultilevelPatch& reference,
                                       const Eigen::Vector2d& pixel0,
                                       const Eigen::Matrix2d& warp,
                                       const PhotometricOptions& options = {});
/// The same reduction (equal within rounding) with the reference side prepared; `options` supplies the
/// gain and Huber settings, the levels and warp are the reference's.
PhotometricReduction reducePhotometric(const ImagePyramid& current,
                                       const PhotometricReference& reference,
                                       const Eigen::Vector2d& pixel0,
                                       const PhotometricOptions& options = {});

/// ROVIO's patch error: RMS over the levels in [min_level, max_level] of
/// (I_k - mean I) - (P_k - mean P) per level (mean removal only, no gain). Empty if no level is
/// usable. Compared against patchRejectionTh = 50 after an update.
std::optional<double> patchError(const ImagePyramid& current,
                                 const MultilevelPatch& reference,
                                 const Eigen::Vector2d& pixel0,
                                 const Eigen::Matrix2d& warp,
                                 int min_level,
                                 int max_level);

struct DiscriminativenessOptions {
  double ratio = 1.1;        ///< a probe counts if its error > ratio x the match error
  int min_count = 2;         ///< how many probes must count
  double error_floor = 1.0;  ///< match errors below this (quantisation level) are raised to it
};

/// ROVIO's discriminativeness test: the match at `pixel0` is unambiguous if at least min_count of
/// the `probes` (level-0 pixels, e.g. the 4 pixels of bearing +-0.02 along both tangent axes) have
/// a patch error larger than ratio x max(error at the match, error_floor). Unusable probes do not
/// count. Probes are evaluated in order only until the answer is known.
bool isDiscriminative(const ImagePyramid& current,
                      const MultilevelPatch& reference,
                      const Eigen::Vector2d& pixel0,
                      const Eigen::Matrix2d& warp,
                      const std::vector<Eigen::Vector2d>& probes,
                      int min_level,
                      int max_level,
                      const DiscriminativenessOptions& options = {});
/// The same test with the error at the match already known (`match_error` = patchError there).
bool isDiscriminativeGivenMatchError(const ImagePyramid& current,
                                     const MultilevelPatch& reference,
                                     double match_error,
                                     const Eigen::Matrix2d& warp,
                                     const std::vector<Eigen::Vector2d>& probes,
                                     int min_level,
                                     int max_level,
                                     const DiscriminativenessOptions& options = {});

}  // namespace rvio::estimator::vision
