// The photometric image update: one iterated EKF update per tracked feature, in slot order,
// each on the state left by the previous one (ROVIO's ImgUpdate).
//
// Measurement of feature i at a linearisation point x: the predicted pixel c = π(μ_i) and the
// reduced photometric residual of its reference patch there (vision/photometric.h):
//   residual r = b_red(c),   H = −A_red · J_pix · J_feat
// with J_pix = dπ/dp_C · M (2×2, camera/pinhole_camera.h) and J_feat selecting the two bearing
// entries of slot i (the feature is expressed in the camera, so the image update reaches pose and
// velocity only through the covariance). Noise R = intensity_noise · I₂.
// Patch warping (doPatchWarping): the filter carries, per feature, the 2×2 tangent-space map
// from the reference bearing to the current one (propagated with the feature's F block); the
// patch is sampled with W = J_pix(now) · warp · J_pix(ref)⁻¹.
// Seeds: the prior and, when the predicted 2σ pixel ellipse is longer than align_seed_sigma_px,
// ROVIO's grid of seeds along its axes (vision::alignmentSeeds). The accepted seed with the
// lowest Mahalanobis distance wins; two accepted seeds that disagree by more than a pixel make
// the match ambiguous (rejected).
// Checks on the updated state before it is committed: χ² gate, convergence, patch error ≤
// patch_rejection, discriminativeness (≥ 2 of the 4 probes at ±step along the tangent axes are
// worse than 1.1× the match).
#pragma once

#include <cstdint>
#include <vector>

#include "rvio/estimator/camera/pinhole_camera.h"
#include "rvio/estimator/estimator_config.h"
#include "rvio/estimator/vision/feature_statistics.h"
#include "rvio/estimator/vision/image_pyramid.h"
#include "rvio/estimator/vision/patch.h"
#include "rvio/estimator/vision/photometric.h"

namespace rvio::estimator {

/// The vision side of a feature slot: appearance and tracking history.
struct FeatureTrack {
  int64_t id = -1;
  vision::MultilevelPatch patch;  ///< reference patch (levels 0..max_level)
  vision::FeatureStatistics stats;
  vision::TrackStatus status = vision::TrackStatus::kTracked;  ///< of the last frame
  TimeNs patch_time_ns = 0;  ///< when the reference patch was (re-)extracted
  Vec2 pixel = Vec2::Zero(); ///< last predicted or updated level-0 pixel
  /// (d pixel / d δμ)⁻¹ when the patch was extracted: with the filter's tangent warp (FeatureState::
  /// warp) it gives the patch's pixel warp W = J_pix(now) · warp · ref_pixel_jacobian_inv.
  Eigen::Matrix2d ref_pixel_jacobian_inv = Eigen::Matrix2d::Identity();
  double mahalanobis2 = 0.0; ///< of the last update
};

/// Outcome counts of one image.
struct ImageUpdateCounts {
  int tracked = 0;
  int failed_alignment = 0;
  int failed_tracking = 0;
  int not_in_frame = 0;
};

/// The pixel warp (reference patch offsets -> current image offsets) of slot `slot`; identity
/// when `use_warping` is false.
Eigen::Matrix2d patchWarp(const FilterState& x, int slot, const FeatureTrack& track,
                          const PinholeCamera& camera, bool use_warping);

/// Starts a fresh reference patch for a track: warp reset, reference pixel Jacobian stored.
void resetPatchWarp(FilterState& x, int slot, FeatureTrack& track, const PinholeCamera& camera);

/// The measurement function of slot `slot` on `pyramid` (exposed for the Jacobian tests): the
/// reduction of `reference` (its patch, warp and levels) at the slot's predicted pixel.
bool photometricMeasurement(const FilterState& x, int slot,
                            const vision::PhotometricReference& reference,
                            const vision::ImagePyramid& pyramid, const PinholeCamera& camera,
                            const vision::PhotometricOptions& options, double border_px,
                            VecX& residual, MatX& H);

/// Runs the update of every active slot; records each track's status (not its statistics).
ImageUpdateCounts updateImage(FilterState& x, std::vector<FeatureTrack>& tracks,
                              const vision::ImagePyramid& pyramid, const PinholeCamera& camera,
                              const VisionConfig& config);

vision::PhotometricOptions photometricOptions(const VisionConfig& config);

}  // namespace rvio::estimator
