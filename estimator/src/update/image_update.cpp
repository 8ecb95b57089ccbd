#include "rvio/estimator/update/image_update.h"

#include <Eigen/Eigenvalues>

#include "rvio/estimator/update/iekf_update.h"
#include "rvio/estimator/vision/patch_alignment.h"

namespace rvio::estimator {

namespace {

// The checks of an updated feature: in frame, patch error, discriminativeness.
bool matchIsGood(const FilterState& c, int slot, const vision::MultilevelPatch& patch,
                 const Eigen::Matrix2d& warp, const vision::ImagePyramid& pyr,
                 const PinholeCamera& cam, const VisionConfig& cfg) {
  const Bearing& mu = c.features[slot].bearing;
  const std::optional<Vec2> px = cam.projectBearing(mu);
  if (!px || !cam.inImage(*px, cfg.border_px)) return false;
  const std::optional<double> err =
      vision::patchError(pyr, patch, *px, warp, cfg.min_level, cfg.max_level);
  if (!err || *err > cfg.patch_rejection) return false;
  if (!cfg.discriminativeness) return true;
  std::vector<Vec2> probes;
  const double s = cfg.discriminativeness_step;
  for (const Vec2& d : {Vec2(s, 0), Vec2(-s, 0), Vec2(0, s), Vec2(0, -s)}) {
    const std::optional<Vec2> p = cam.projectBearing(mu.boxPlus(d));
    if (p) probes.push_back(*p);
  }
  vision::DiscriminativenessOptions o;
  o.ratio = cfg.discriminativeness_ratio;
  return vision::isDiscriminativeGivenMatchError(pyr, patch, *err, warp, probes, cfg.min_level,
                                                 cfg.max_level, o);
}

vision::TrackStatus statusOf(UpdateStatus s) {
  switch (s) {
    case UpdateStatus::kAccepted: return vision::TrackStatus::kTracked;
    case UpdateStatus::kGated:
    case UpdateStatus::kNumericFailure: return vision::TrackStatus::kFailedTracking;
    default: return vision::TrackStatus::kFailedAlignment;
  }
}

}  // namespace

vision::PhotometricOptions photometricOptions(const VisionConfig& c) {
  vision::PhotometricOptions o;
  o.min_level = c.min_level;
  o.max_level = c.max_level;
  o.min_gain = c.min_gain;
  o.use_huber = c.use_huber;
  o.huber_threshold = c.huber_threshold;
  return o;
}

Eigen::Matrix2d patchWarp(const FilterState& x, int slot, const FeatureTrack& track,
                          const PinholeCamera& camera, bool use_warping) {
  if (!use_warping) return Eigen::Matrix2d::Identity();
  Eigen::Matrix2d j_pix;
  if (!camera.projectBearing(x.features[slot].bearing, &j_pix)) return Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d w = j_pix * x.features[slot].warp * track.ref_pixel_jacobian_inv;
  // A degenerate or wildly stretched warp is not trusted.
  const double det = w.determinant();
  if (!w.allFinite() || det < 0.1 || det > 10.0) return Eigen::Matrix2d::Identity();
  return w;
}

void resetPatchWarp(FilterState& x, int slot, FeatureTrack& track, const PinholeCamera& camera) {
  x.features[slot].warp.setIdentity();
  Eigen::Matrix2d j_pix;
  track.ref_pixel_jacobian_inv = Eigen::Matrix2d::Identity();
  if (camera.projectBearing(x.features[slot].bearing, &j_pix) &&
      std::abs(j_pix.determinant()) > 1e-12) {
    track.ref_pixel_jacobian_inv = j_pix.inverse();
  }
}

bool photometricMeasurement(const FilterState& x, int slot,
                            const vision::PhotometricReference& reference,
                            const vision::ImagePyramid& pyramid, const PinholeCamera& camera,
                            const vision::PhotometricOptions& options, double border_px,
                            VecX& residual, MatX& H) {
  Eigen::Matrix2d j_pix;
  const std::optional<Vec2> px = camera.projectBearing(x.features[slot].bearing, &j_pix);
  if (!px || !camera.inImage(*px, border_px)) return false;
  const vision::PhotometricReduction red =
      vision::reducePhotometric(pyramid, reference, *px, options);
  if (!red.valid) return false;
  residual = red.b_red;
  H.setZero(2, x.layout.dim());
  H.block<2, 2>(0, x.layout.bearing(slot)) = -red.A_red * j_pix;
  return true;
}

ImageUpdateCounts updateImage(FilterState& x, std::vector<FeatureTrack>& tracks,
                              const vision::ImagePyramid& pyramid, const PinholeCamera& camera,
                              const VisionConfig& cfg) {
  ImageUpdateCounts counts;
  const vision::PhotometricOptions popt = photometricOptions(cfg);
  const MatX R = cfg.intensity_noise * MatX::Identity(2, 2);
  for (int slot = 0; slot < x.layout.num_features; ++slot) {
    if (!x.features[slot].active) continue;
    FeatureTrack& track = tracks[slot];
    Eigen::Matrix2d j_pix;
    const std::optional<Vec2> px = camera.projectBearing(x.features[slot].bearing, &j_pix);
    const Eigen::Matrix2d warp = patchWarp(x, slot, track, camera, cfg.patch_warping);
    if (!px || !camera.inImage(*px, cfg.border_px) ||
        !vision::MultilevelPatch::fits(pyramid, *px, cfg.max_level, warp)) {
      track.status = vision::TrackStatus::kNotInFrame;
      ++counts.not_in_frame;
      continue;
    }
    track.pixel = *px;
    const int b = x.layout.bearing(slot);

    // Seeds: the prior, plus ROVIO's grid along the long axes of an uncertain prediction.
    std::vector<VecX> seeds{VecX()};
    const Eigen::Matrix2d px_cov = j_pix * x.P.block<2, 2>(b, b) * j_pix.transpose();
    vision::SeedOptions sopt;
    sopt.convergence_range_px = cfg.align_seed_sigma_px;
    const std::vector<Vec2> seed_px = vision::alignmentSeeds(*px, px_cov, sopt);
    for (std::size_t k = 1; k < seed_px.size(); ++k) {
      if (!camera.inImage(seed_px[k], cfg.border_px)) continue;
      VecX seed = VecX::Zero(x.layout.dim());
      seed.segment<2>(b) =
          Bearing::fromVector(camera.unproject(seed_px[k])).boxMinus(x.features[slot].bearing);
      seeds.push_back(seed);
    }

    // the reference rows are the same at every iteration and seed
    const vision::PhotometricReference reference(track.patch, warp, popt.min_level,
                                                 popt.max_level);
    auto h = [&](const FilterState& s, VecX& r, MatX& H) {
      return photometricMeasurement(s, slot, reference, pyramid, camera, popt, cfg.border_px, r,
                                    H);
    };
    IekfOptions opt;
    opt.max_iterations = cfg.iekf_max_iterations;
    opt.stop_norm = cfg.iekf_stop_norm;
    opt.chi2_threshold = cfg.chi2_threshold;
    opt.measured_feature = slot;  // photometricMeasurement reads only this slot
    opt.accept = [&](const FilterState& c) {
      return matchIsGood(c, slot, track.patch, warp, pyramid, camera, cfg);
    };

    UpdateStatus worst = UpdateStatus::kInvalid;
    bool accepted = false;
    bool ambiguous = false;
    double d2 = 0.0;
    if (seeds.size() == 1) {
      const UpdateResult res = iekfUpdate(x, R, h, opt);  // x changes only if accepted
      accepted = res.status == UpdateStatus::kAccepted;
      worst = res.status;
      d2 = res.mahalanobis2;
    } else {
      // The seeds' updates are means only; the covariance is computed for the one kept.
      opt.defer_covariance = true;
      std::optional<FilterState> best;
      UpdateResult best_res;
      Vec2 best_px = Vec2::Zero();  // (not an optional: GCC 12 warns it maybe-uninitialized)
      bool have_best_px = false;
      for (const VecX& seed : seeds) {
        opt.initial_delta = seed;
        FilterState candidate;
        UpdateResult res = iekfUpdate(x, candidate, R, h, opt);
        if (res.status != UpdateStatus::kAccepted) {
          if (res.status == UpdateStatus::kGated) worst = res.status;
          continue;
        }
        const std::optional<Vec2> upx = camera.projectBearing(candidate.features[slot].bearing);
        if (have_best_px && upx && (*upx - best_px).norm() > 1.0) {
          ambiguous = true;  // final: the feature fails whatever the remaining seeds give
          break;
        }
        if (!best || res.mahalanobis2 < d2) {
          d2 = res.mahalanobis2;
          have_best_px = upx.has_value();
          if (upx) best_px = *upx;
          best = std::move(candidate);
          best_res = std::move(res);
        }
      }
      if (best && !ambiguous) {
        finishCovariance(x, R, best_res, opt, *best);
        x = std::move(*best);
        accepted = true;
      }
    }
    if (accepted) {
      track.status = vision::TrackStatus::kTracked;
      track.pixel = camera.projectBearing(x.features[slot].bearing).value_or(track.pixel);
      track.mahalanobis2 = d2;
      ++counts.tracked;
    } else {
      track.status = ambiguous ? vision::TrackStatus::kFailedAlignment : statusOf(worst);
      if (track.status == vision::TrackStatus::kFailedTracking) {
        ++counts.failed_tracking;
      } else {
        ++counts.failed_alignment;
      }
    }
  }
  return counts;
}

}  // namespace rvio::estimator
