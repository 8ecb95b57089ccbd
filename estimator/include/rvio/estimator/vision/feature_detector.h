// FAST detection on pyramid levels with a patch score and ROVIO's bucketing.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "rvio/estimator/vision/image_pyramid.h"
#include "rvio/estimator/vision/patch.h"

namespace rvio::estimator::vision {

struct DetectorOptions {
  int min_level = 1;  ///< FAST runs on levels min_level..max_level
  int max_level = 2;
  int fast_threshold = 5;   ///< cv::FAST intensity threshold, non-max suppression on
  int patch_max_level = 2;  ///< candidates get patches on levels 0..patch_max_level
  int score_min_level = 1;  ///< score = trace of the structure tensor over these levels
  int score_max_level = 2;
  double min_score = 5.0;  ///< candidates below are dropped
  double valid_radius_px = std::numeric_limits<double>::infinity();  ///< from the image centre
  double cell_size_px = 32.0;  ///< pre-selection grid (level-0 px) before the patch score ...
  int max_per_cell = 4;        ///< ... keeps the strongest FAST responses per cell (0: keep all)
  int num_buckets = 100;
  double bucket_radius_px = 100.0;  ///< existing/added features demote candidates within this
};

struct FeatureCandidate {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< level 0
  int level = 0;                                    ///< level FAST found it on
  double score = 0.0;                               ///< MultilevelPatch::score(score levels)
};

/// A selected new feature with its reference patch.
struct DetectedFeature {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< level 0
  int level = 0;
  double score = 0.0;
  MultilevelPatch patch;  ///< levels 0..patch_max_level, all valid
};

/// The FAST corners (non-max suppressed) on the detection levels whose patch fits on levels
/// 0..patch_max_level, inside valid_radius_px, with score >= min_score; level-0 pixels. Before
/// scoring, only the max_per_cell strongest FAST responses of every cell_size_px cell are kept:
/// bucketing picks at most one feature per cell anyway, and scoring all corners of a textured
/// image (thousands at threshold 5) would cost tens of ms. Empty for an empty pyramid.
std::vector<FeatureCandidate> detectCandidates(const ImagePyramid& pyramid,
                                               const DetectorOptions& options = {});

/// detectCandidates(pyramid, options) computed once per pyramid and options (ImagePyramid::memo):
/// the estimators of several configurations on one shared image score its corners once. Valid
/// until the pyramid is rebuilt. Throws std::out_of_range for a pyramid never built.
const std::vector<FeatureCandidate>& sharedCandidates(const ImagePyramid& pyramid,
                                                      const DetectorOptions& options = {});

/// ROVIO's bucketing. Relative score r = score / max score gives bucket ceil((B-1) r^0.25)
/// (B = num_buckets). Each existing or already selected feature at distance d < t
/// (t = bucket_radius_px) demotes a candidate by floor((t^2 - d^2) / t^2 B) buckets (not below 0).
/// Repeatedly picks the candidate in the highest bucket (ties: higher score, then lower index),
/// never from bucket 0, until max_new are picked. Returns indices into `candidates`.
std::vector<int> selectByBucketing(const std::vector<FeatureCandidate>& candidates,
                                   const std::vector<Eigen::Vector2d>& existing_pixels,
                                   int max_new,
                                   const DetectorOptions& options = {});

/// sharedCandidates + selectByBucketing + patch extraction: up to max_new features, best first.
std::vector<DetectedFeature> detectFeatures(const ImagePyramid& pyramid,
                                            const std::vector<Eigen::Vector2d>& existing_pixels,
                                            int max_new,
                                            const DetectorOptions& options = {});

}  // namespace rvio::estimator::vision
