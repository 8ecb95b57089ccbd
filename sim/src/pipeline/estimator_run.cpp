// Odometry (rvio/estimator/odometry.h) on the message stream: one per configuration, fed every
// message, its outputs collected as the configuration's trajectory.
#include "estimator_run.h"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <stdexcept>

#include "rvio/estimator/feature_image.h"
#include "rvio/estimator/odometry.h"
#include "rvio/estimator/odometry_overrides.h"

namespace rvio::sim {
namespace {

/// Every input the estimator rejected, by its Health counter's name (metrics.json "rejected").
std::map<std::string, int64_t> rejectedCounts(const estimator::Health& h) {
  return {{"imu_nonfinite", h.imu_nonfinite},   {"imu_duplicate", h.imu_duplicate},
          {"imu_out_of_order", h.imu_out_of_order}, {"images_empty", h.images_empty},
          {"images_wrong_size", h.images_wrong_size}, {"images_black", h.images_black},
          {"images_late", h.images_late},       {"radar_invalid", h.radar_invalid},
          {"radar_late", h.radar_late},         {"radar_ignored", h.radar_ignored},
          {"before_init", h.before_init}};
}

/// The position, attitude and velocity blocks of an output's error-state covariance
/// (estimator/state/state_layout.h) and its body velocity, for the run folder's NEES.
eval::CovarianceRecord covarianceOf(const estimator::EstimatorOutput& o) {
  using L = estimator::StateLayout;
  eval::CovarianceRecord r;
  r.t_ns = o.t_ns;
  r.v_B = o.v_B;
  r.P_pos = o.covariance.block<3, 3>(L::kPos, L::kPos);
  r.P_att = o.covariance.block<3, 3>(L::kAtt, L::kAtt);
  r.P_vel = o.covariance.block<3, 3>(L::kVel, L::kVel);
  return r;
}

class EstimatorRun : public ConfigurationRun {
 public:
  EstimatorRun(const std::string& name, const estimator::OdometryConfig& config)
      : name_(name), odometry_(config) {
    // every fused scan recorded for the run folder's radar-update figure
    odometry_.setRadarScanObserver(
        [this](const RadarScan& scan, const estimator::radar::RadarScanReport& report) {
          eval::RadarUpdateRecord record;
          record.t_ns = scan.t_ns;
          record.radar_points = static_cast<int>(scan.points.size());
          record.doppler_inliers = report.doppler.accepted;
          // rrxio fuses one ego velocity: the points behind an accepted velocity update
          if (report.velocity_update == estimator::UpdateStatus::kAccepted) {
            record.doppler_inliers += static_cast<int>(report.ego_velocity.inliers.size());
          }
          updates_.push_back(record);
        });
  }

  void onImu(const ImuSample& m) override {
    odometry_.addImu(m);
    drain();
  }
  void onImage(const Image& m) override {
    if (!feature_dir_.empty()) pending_images_.push_back(m);
    odometry_.addImage(m);
    drain();
  }
  void saveFeatureImages(const std::string& dir) override {
    if (!odometry_.config().estimator.vision.enabled) return;
    std::filesystem::create_directories(dir);
    feature_dir_ = dir;
  }
  void sharePyramids(std::shared_ptr<SharedPyramids> pyramids) override {
    if (!odometry_.config().estimator.vision.enabled || !pyramids) return;
    odometry_.setPyramidSource([pyramids](const Image& image, int levels) {
      return pyramids->get(image, levels);
    });
  }
  void onRadar(const RadarScan& m) override {
    odometry_.addRadar(m);
    drain();
  }
  eval::ConfigurationOutput output() const override {
    eval::ConfigurationOutput out;
    out.name = name_;
    out.estimate = poses_;
    out.estimator_reported_divergence = odometry_.health().diverged;
    out.radar_updates = updates_;
    out.radar_extrinsic = extrinsics_;
    out.rejected = rejectedCounts(odometry_.health());
    out.covariance = covariance_;
    return out;
  }

 private:
  void drain() {
    for (const estimator::EstimatorOutput& o : odometry_.takeOutputs()) {
      if (!feature_dir_.empty() && o.source == estimator::EstimatorOutput::Source::kImage) {
        writeFeatureImage(o);
      }
      if (!poses_.empty() && o.t_ns <= poses_.back().t_ns) continue;  // one pose per stamp
      eval::StampedPose p;
      p.t_ns = o.t_ns;
      p.p_IB_I = o.p_IB_I;
      p.q_IB = o.q_IB;
      poses_.push_back(p);
      if (covariance_.empty() || o.t_ns - covariance_.back().t_ns >= 100'000'000) {
        covariance_.push_back(covarianceOf(o));  // at most 10 Hz; read only: estimates unchanged
      }
      if (o.radar && estimatesRadarExtrinsics() &&
          (extrinsics_.empty() || o.t_ns - extrinsics_.back().t_ns >= 100'000'000)) {
        eval::ExtrinsicRecord e;  // at most 10 Hz
        e.t_ns = o.t_ns;
        e.p_BR_B = o.radar->p_BS_B;
        e.q_BR = o.radar->q_BS;
        extrinsics_.push_back(e);
      }
    }
  }

  bool estimatesRadarExtrinsics() const {
    const estimator::radar::RadarFusionConfig& radar = odometry_.config().radar;
    return radar.mode != estimator::radar::RadarMode::kOff && radar.estimate_extrinsics;
  }

  // The image an output was computed from (images wait in pending_images_ until processed).
  void writeFeatureImage(const estimator::EstimatorOutput& o) {
    while (!pending_images_.empty() && pending_images_.front().t_ns < o.t_ns) {
      pending_images_.pop_front();  // rejected or dropped by the estimator: nothing to draw
    }
    if (pending_images_.empty() || pending_images_.front().t_ns != o.t_ns) return;
    const std::string path = feature_dir_ + "/" + std::to_string(o.t_ns) + ".png";
    if (!cv::imwrite(path, feature_drawer_.draw(pending_images_.front().gray, o))) {
      throw std::runtime_error("cannot write " + path);
    }
    pending_images_.pop_front();
  }

  std::string name_;
  estimator::Odometry odometry_;
  std::string feature_dir_;  // empty: no feature images
  std::deque<Image> pending_images_;
  estimator::FeatureImageDrawer feature_drawer_;
  eval::Trajectory poses_;
  std::vector<eval::RadarUpdateRecord> updates_;
  std::vector<eval::ExtrinsicRecord> extrinsics_;
  std::vector<eval::CovarianceRecord> covariance_;
};

}  // namespace

estimator::OdometryConfig harnessOdometryConfig(const std::string& name,
                                                       const DatasetCalibration& calibration,
                                                       const EstimatorSettings& settings) {
  estimator::OdometryConfig config = estimator::OdometryConfig::preset(name);
  if (calibration.camera) config.estimator.camera = *calibration.camera;
  config.estimator.filter.camera = calibration.T_BC;
  config.estimator.filter.radar = radarPrior(calibration.T_BR, settings);
  if (calibration.radar) {
    const std::optional<double>& sigma = calibration.radar->doppler_noise_std_mps;
    if (sigma) config.radar.doppler.noise_variance = *sigma * *sigma;
    // the bearing-noise term of the Doppler update, from the radar's stated angular resolution
    config.radar.doppler.angular_resolution_deg =
        std::max(calibration.radar->az_resolution_deg, calibration.radar->el_resolution_deg);
    // the recovery's aliasing guard needs the radar's Doppler limit
    config.radar.doppler.max_unambiguous_speed_mps = calibration.radar->v_max_mps;
  }
  estimator::applyOdometryOverrides(settings.overrides, config);
  return config;
}

std::unique_ptr<ConfigurationRun> makeEstimatorRun(const std::string& name,
                                                   const DatasetCalibration& calibration,
                                                   const EstimatorSettings& settings) {
  const estimator::OdometryConfig config =
      harnessOdometryConfig(name, calibration, settings);
  return std::make_unique<EstimatorRun>(name, config);
}

}  // namespace rvio::sim
