#include "rvio/estimator/vision/feature_detector.h"

#include <algorithm>
#include <cmath>
#include <sstream>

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

/// The memo key of detectCandidates: every option it reads (doubles exactly, in hex).
std::string candidatesKey(const DetectorOptions& o) {
  std::ostringstream key;
  key << std::hexfloat << "detectCandidates " << o.min_level << ' ' << o.max_level << ' '
      << o.fast_threshold << ' ' << o.patch_max_level << ' ' << o.score_min_level << ' '
      << o.score_max_level << ' ' << o.min_score << ' ' << o.valid_radius_px << ' '
      << o.cell_size_px << ' ' << o.max_per_cell;
  return key.str();
}

}  // namespace

const std::vector<FeatureCandidate>& sharedCandidates(const ImagePyramid& pyramid,
                                                      const DetectorOptions& options) {
  return pyramid.memo<std::vector<FeatureCandidate>>(
      candidatesKey(options), [&] { return detectCandidates(pyramid, options); });
}

std::vector<FeatureCandidate> detectCandidates(const ImagePyramid& pyramid,
                                               const DetectorOptions& options) {
  std::vector<FeatureCandidate> out;
  if (pyramid.empty()) return out;
  const cv::Mat& image0 = pyramid.level(0);
  const Eigen::Vector2d centre(0.5 * (image0.cols - 1), 0.5 * (image0.rows - 1));

  // FAST corners that fit, with their response
  struct Corner {
    Eigen::Vector2d pixel;
    int level;
    float response;
    int cell;
  };
  std::vector<Corner> corners;
  const bool gridded = options.max_per_cell > 0 && options.cell_size_px > 0.0;
  const int cells_x = gridded ? static_cast<int>(std::ceil(image0.cols / options.cell_size_px)) : 1;
  const int last = std::min(options.max_level, pyramid.numLevels() - 1);
  for (int l = std::max(options.min_level, 0); l <= last; ++l) {
    for (const cv::KeyPoint& kp : pyramid.fastCorners(l, options.fast_threshold)) {
      const Eigen::Vector2d pixel = pyramid.toLevel0(Eigen::Vector2d(kp.pt.x, kp.pt.y), l);
      if ((pixel - centre).norm() > options.valid_radius_px) continue;
      if (!MultilevelPatch::fits(pyramid, pixel, options.patch_max_level)) continue;
      const int cell = gridded ? static_cast<int>(pixel.y() / options.cell_size_px) * cells_x +
                                     static_cast<int>(pixel.x() / options.cell_size_px)
                               : 0;
      corners.push_back({pixel, l, kp.response, cell});
    }
  }

  // keep the strongest responses per cell: a small sorted top-k per cell, ties to the earlier
  std::vector<const Corner*> kept;
  if (gridded) {
    const int cells_y = static_cast<int>(std::ceil(image0.rows / options.cell_size_px));
    const int k = options.max_per_cell;
    std::vector<const Corner*> top(static_cast<size_t>(cells_x) * cells_y * k, nullptr);
    for (const Corner& c : corners) {
      const Corner** slot = top.data() + static_cast<size_t>(c.cell) * k;
      if (slot[k - 1] && slot[k - 1]->response >= c.response) continue;
      int i = k - 1;
      for (; i > 0 && (!slot[i - 1] || slot[i - 1]->response < c.response); --i)
        slot[i] = slot[i - 1];
      slot[i] = &c;
    }
    for (const Corner* c : top) {
      if (c) kept.push_back(c);
    }
  } else {
    for (const Corner& c : corners) kept.push_back(&c);
  }
  for (const Corner* c : kept) {
    const MultilevelPatch patch = MultilevelPatch::extractLevels(
        pyramid, c->pixel, options.score_min_level, options.score_max_level);
    const double score = patch.score(options.score_min_level, options.score_max_level);
    if (!(score >= options.min_score)) continue;
    out.push_back({c->pixel, c->level, score});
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

std::vector<DetectedFeature> detectFeatures(const ImagePyramid& pyramid,
                                            const std::vector<Eigen::Vector2d>& existing_pixels,
                                            int max_new,
                                            const DetectorOptions& options) {
  if (pyramid.empty()) return {};
  const std::vector<FeatureCandidate>& candidates = sharedCandidates(pyramid, options);
  std::vector<DetectedFeature> out;
  for (int i : selectByBucketing(candidates, existing_pixels, max_new, options)) {
    const FeatureCandidate& c = candidates[i];
    out.push_back({c.pixel,
                   c.level,
                   c.score,
                   MultilevelPatch::extract(pyramid, c.pixel, options.patch_max_level)});
  }
  return out;
}

}  // namespace rvio::estimator::vision
