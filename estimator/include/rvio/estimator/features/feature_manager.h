// Feature management after each image update (ROVIO's commonPostProcess): statistics, removal
// of bad features, patch refresh, detection of new features and their initialisation.
//
// Removal: a feature goes when its statistics are not good (quality·visibility ≤
// upper − (upper − lower)·global quality), when ρ is not finite or ≤ 0, or when it is behind the
// camera. If fewer than min_good_fraction·N slots are then tracked or free, untracked features
// are removed with bounds scaled by 1.1, 1.21, ... until enough are.
// Detection (when fewer than detect_below_fraction·N slots are active): FAST + score + bucketing
// (vision/feature_detector.h) around the existing features' pixels.
// Initialisation: μ = the candidate pixel's bearing; ρ from the depth hook if it gives one, else
// the median ρ of the in-front features with σ_ρ/ρ < median_max_relative_sigma (if at least
// median_min_features), else 1/init_distance_m; Var(ρ) = factor·ρ², bearing variance
// init_bearing_var; cross-covariances zero.
#pragma once

#include <functional>
#include <optional>

#include "rvio/estimator/update/image_update.h"

namespace rvio::estimator {

/// An external depth prior for a new feature (e.g. RadVIO's radar voxel map): the distance d
/// along the bearing, in m, and its own inverse-distance variance Var(ρ) = factor · ρ² (a measured
/// distance is far surer than the fallback's 4 ρ², so it must not inherit that).
struct DepthPrior {
  double distance_m = 10.0;
  double inv_distance_var_factor = 0.5;
};
/// Given the state and the new feature's unit bearing in C, an optional depth prior.
using DepthInitializer = std::function<std::optional<DepthPrior>(const FilterState&, const Vec3&)>;

struct FeatureManagementCounts {
  int removed = 0;
  int added = 0;
  int refreshed = 0;
};

/// The median inverse distance used to initialise new features (or the fallback).
double medianInverseDistance(const FilterState& x, const VisionConfig& cfg);

/// Runs statistics, removal, refresh and detection for the image at `t_ns`.
FeatureManagementCounts manageFeatures(FilterState& x, std::vector<FeatureTrack>& tracks,
                                       const vision::ImagePyramid& pyramid,
                                       const PinholeCamera& camera, const VisionConfig& cfg,
                                       TimeNs t_ns, int64_t& next_id,
                                       const DepthInitializer& depth_initializer = {});

}  // namespace rvio::estimator
