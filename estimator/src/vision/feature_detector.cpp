#include "rvio/estimator/vision/feature_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/features2d.hpp>

namespace rvio::estimator::vision {
namespace {

/// Lowers the bucket of every candidate near `pixel` (ROVIO's distance penalty).
void demoteNear(const std::vector<FeatureCandidate>& candidates,
                const Eigen::Vector2d& pixel,
                const DetectorOptions& options,
                std::vector<int>& buckets) {
  const double t2 = options.bucket_radius_px * options.bucket_radius_px;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (buckets[i] <= 0) continue;
    const double d2 = (candidates[i].pixel - pixel).squaredNorm();
    if (d2 >= t2) continue;
    const int demotion = static_cast<int>((t2 - d2) / t2 * options.num_buckets);
    buckets[i] = std::max(0, buckets[i] - demotion);
  }
}

}  // namespace

std::vector<FeatureCandidate> detectCandidates(const ImagePyramid& pyramid,
                                               const DetectorOptions& options) {
  std::vector<FeatureCandidate> out;
  if (pyramid.empty()) return out;
  const Eigen::Vector2d centre(0.5 * (pyramid.level(0).cols - 1),
                               0.5 * (pyramid.level(0).rows - 1));
  std::vector<cv::KeyPoint> keypoints;
  const int last = std::min(options.max_level, pyramid.numLevels() - 1);
  for (int l = std::max(options.min_level, 0); l <= last; ++l) {
    keypoints.clear();
    cv::FAST(pyramid.level(l), keypoints, options.fast_threshold, true);
    for (const cv::KeyPoint& kp : keypoints) {
      FeatureCandidate c;
      c.pixel = pyramid.toLevel0(Eigen::Vector2d(kp.pt.x, kp.pt.y), l);
      if ((c.pixel - centre).norm() > options.valid_radius_px) continue;
      c.level = l;
      c.patch = MultilevelPatch::extract(pyramid, c.pixel, options.patch_max_level);
      if (!c.patch.isValidRange(0, options.patch_max_level)) continue;
      c.score = c.patch.score(options.score_min_level, options.score_max_level);
      if (!(c.score >= options.min_score)) continue;
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<int> selectByBucketing(const std::vector<FeatureCandidate>& candidates,
                                   const std::vector<Eigen::Vector2d>& existing_pixels,
                                   int max_new,
                                   const DetectorOptions& options) {
  std::vector<int> picked;
  if (candidates.empty() || max_new <= 0) return picked;
  double max_score = 0.0;
  for (const FeatureCandidate& c : candidates) max_score = std::max(max_score, c.score);
  if (!(max_score > 0.0)) return picked;

  // relative score -> bucket; the 4th root spreads the weak end over many buckets
  std::vector<int> buckets(candidates.size());
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double rel = std::max(candidates[i].score, 0.0) / max_score;
    buckets[i] = static_cast<int>(std::ceil((options.num_buckets - 1) * std::pow(rel, 0.25)));
  }
  for (const Eigen::Vector2d& p : existing_pixels) demoteNear(candidates, p, options, buckets);

  while (static_cast<int>(picked.size()) < max_new) {
    int best = -1;
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (buckets[i] <= 0) continue;
      if (best < 0 || buckets[i] > buckets[best] ||
          (buckets[i] == buckets[best] && candidates[i].score > candidates[best].score)) {
        best = static_cast<int>(i);
      }
    }
    if (best < 0) break;
    picked.push_back(best);
    buckets[best] = 0;
    demoteNear(candidates, candidates[best].pixel, options, buckets);
  }
  return picked;
}

std::vector<FeatureCandidate> detectFeatures(const ImagePyramid& pyramid,
                                             const std::vector<Eigen::Vector2d>& existing_pixels,
                                             int max_new,
                                             const DetectorOptions& options) {
  std::vector<FeatureCandidate> candidates = detectCandidates(pyramid, options);
  std::vector<FeatureCandidate> out;
  for (int i : selectByBucketing(candidates, existing_pixels, max_new, options)) {
    out.push_back(std::move(candidates[i]));
  }
  return out;
}

}  // namespace rvio::estimator::vision
