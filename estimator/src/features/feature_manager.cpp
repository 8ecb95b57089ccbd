#include "rvio/estimator/features/feature_manager.h"

#include <algorithm>
#include <cmath>

#include "rvio/estimator/vision/feature_detector.h"
#include "rvio/estimator/vision/feature_management.h"

namespace rvio::estimator {

namespace {

using vision::TrackStatus;

bool isHealthy(const FeatureState& f) {
  return std::isfinite(f.inv_distance) && f.inv_distance > 0.0 && f.bearing.vector().z() > 0.0;
}

}  // namespace

double medianInverseDistance(const FilterState& x, const VisionConfig& cfg) {
  std::vector<vision::DepthVote> votes;
  for (int i = 0; i < x.layout.num_features; ++i) {
    const FeatureState& f = x.features[i];
    if (!f.active) continue;
    const double var = x.P(x.layout.invDistance(i), x.layout.invDistance(i));
    vision::DepthVote v;
    v.inverse_distance = f.inv_distance;
    v.relative_sigma = std::sqrt(std::max(var, 0.0)) / std::abs(f.inv_distance);  // σ_d/d = σ_ρ/ρ
    v.in_front = isHealthy(f);
    votes.push_back(v);
  }
  vision::DepthInitOptions o;
  o.fallback_inverse_distance = 1.0 / cfg.init_distance_m;
  o.max_relative_sigma = cfg.median_max_relative_sigma;
  o.min_votes = cfg.median_min_features;
  return vision::initialInverseDistance(votes, o);
}

FeatureManagementCounts manageFeatures(FilterState& x, std::vector<FeatureTrack>& tracks,
                                       const vision::ImagePyramid& pyramid,
                                       const PinholeCamera& camera, const VisionConfig& cfg,
                                       TimeNs t_ns, int64_t& next_id,
                                       const DepthInitializer& depth_initializer) {
  FeatureManagementCounts counts;
  const int n = x.layout.num_features;
  auto remove = [&](int i) {
    x.removeFeature(i);
    tracks[i] = FeatureTrack();
    ++counts.removed;
  };
  // Statistics and removal.
  std::vector<vision::SlotState> slots(n);
  for (int i = 0; i < n; ++i) {
    if (!x.features[i].active) continue;
    tracks[i].stats.record(tracks[i].status);
    slots[i].statistics = &tracks[i].stats;
    slots[i].tracked_this_frame = tracks[i].status == TrackStatus::kTracked;
  }
  vision::RemovalOptions ropt;
  ropt.upper = cfg.tracking_upper;
  ropt.lower = cfg.tracking_lower;
  ropt.min_good_fraction = cfg.min_good_fraction;
  for (int i : vision::selectFeaturesToRemove(slots, ropt)) remove(i);
  for (int i = 0; i < n; ++i) {
    if (x.features[i].active && !isHealthy(x.features[i])) remove(i);
  }

  // Patch refresh of well-tracked features.
  for (int i = 0; i < n; ++i) {
    FeatureTrack& t = tracks[i];
    if (!x.features[i].active || t.status != TrackStatus::kTracked) continue;
    const double age_s = nsToSeconds(t_ns - t.patch_time_ns);
    if (age_s < cfg.refresh_interval_s) continue;
    const vision::MultilevelPatch fresh =
        vision::MultilevelPatch::extract(pyramid, t.pixel, cfg.max_level);
    if (!fresh.isValidRange(0, cfg.max_level)) continue;
    vision::RefreshOptions fopt;
    fopt.interval_s = cfg.refresh_interval_s;
    fopt.min_score = cfg.refresh_min_score;
    fopt.score_ratio = cfg.refresh_score_ratio;
    if (vision::shouldRefreshPatch(true, age_s, fresh.score(cfg.min_level, cfg.max_level),
                                   t.patch.score(cfg.min_level, cfg.max_level), fopt)) {
      t.patch = fresh;
      t.patch_time_ns = t_ns;
      resetPatchWarp(x, i, t, camera);
      ++counts.refreshed;
    }
  }

  // Detection and initialisation.
  const int active = x.activeFeatureCount();
  if (n == 0 || active >= cfg.detect_below_fraction * n) return counts;
  std::vector<Eigen::Vector2d> existing;
  for (int i = 0; i < n; ++i) {
    if (x.features[i].active) existing.push_back(tracks[i].pixel);
  }
  vision::DetectorOptions dopt;
  dopt.min_level = cfg.min_level;
  dopt.max_level = cfg.max_level;
  dopt.fast_threshold = cfg.fast_threshold;
  dopt.patch_max_level = cfg.max_level;
  dopt.score_min_level = cfg.min_level;
  dopt.score_max_level = cfg.max_level;
  dopt.min_score = cfg.min_score;
  dopt.num_buckets = cfg.num_buckets;
  dopt.bucket_radius_px = cfg.bucket_radius_px;
  const std::vector<vision::DetectedFeature> found =
      vision::detectFeatures(pyramid, existing, n - active, dopt);
  const double median_rho = medianInverseDistance(x, cfg);
  int slot = 0;
  for (const vision::DetectedFeature& c : found) {
    if (!camera.inImage(c.pixel, cfg.border_px)) continue;
    while (slot < n && x.features[slot].active) ++slot;
    if (slot == n) break;
    const Vec3 mu = camera.unproject(c.pixel);
    double rho = median_rho;
    double var_factor = cfg.init_inv_distance_var_factor;
    if (depth_initializer) {
      if (const std::optional<DepthPrior> prior = depth_initializer(x, mu)) {
        if (prior->distance_m > 0.0 && std::isfinite(prior->distance_m)) {
          rho = 1.0 / prior->distance_m;
          var_factor = prior->inv_distance_var_factor;
        }
      }
    }
    rho = std::max(rho, cfg.min_inv_distance);
    FeatureState& f = x.features[slot];
    f.active = true;
    f.bearing = Bearing::fromVector(mu);
    f.inv_distance = rho;
    x.resetFeatureCovariance(slot, cfg.init_bearing_var,
                             var_factor * rho * rho);
    FeatureTrack& t = tracks[slot];
    t = FeatureTrack();
    t.id = next_id++;
    t.patch = c.patch;
    t.patch_time_ns = t_ns;
    t.pixel = c.pixel;
    t.status = TrackStatus::kTracked;
    resetPatchWarp(x, slot, t, camera);
    ++counts.added;
  }
  return counts;
}

}  // namespace rvio::estimator
