// One estimator configuration consuming the message stream, and what it produced for the run
// folder. The four configurations of the paper (rio, vio, radvio, rrxio) come from the estimator
// library; `imu` is strapdown dead reckoning from rest, a check of the pipeline itself (it drifts
// quadratically and is not part of the results table).
//
// Plugging the estimator in: makeConfigurationRun() builds an adapter that forwards onImu /
// onImage / onRadar to the estimator facade and collects its output poses (see
// src/run/estimator_configuration.cpp). Every configuration is built from the same
// DatasetCalibration, live or replayed, so replay equals the live run.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rvio/estimator/odometry_config.h"
#include "rvio/eval/run_folder.h"
#include "rvio/sim/stream/dataset.h"
#include "rvio/sim/stream/estimator_settings.h"
#include "rvio/sim/stream/message_stream.h"
#include "rvio/sim/pipeline/shared_pyramids.h"

namespace rvio::sim {

class ConfigurationRun : public MessageSink {
 public:
  /// The estimate (poses at the estimator's output stamps), divergence flag, radar update records
  /// and radar extrinsic estimates.
  virtual eval::ConfigurationOutput output() const = 0;
  /// From now on, write every processed image with the tracked features drawn on it as
  /// DIR/<t_ns>.png (estimator/feature_image.h). Configurations without vision ignore it.
  virtual void saveFeatureImages(const std::string& dir) { (void)dir; }
  /// From now on, take each image's pyramid from `pyramids`, shared with the other
  /// configurations fed the same stream (same estimates). Configurations without vision ignore it.
  virtual void sharePyramids(std::shared_ptr<SharedPyramids> pyramids) { (void)pyramids; }
};

/// The paper's four, in the table's order.
const std::vector<std::string>& paperConfigurationNames();
/// Everything --configs accepts.
const std::vector<std::string>& knownConfigurationNames();

/// Throws std::invalid_argument for a name not in knownConfigurationNames(); any exception if the
/// configuration cannot run on this calibration (e.g. vio without a camera, an estimator
/// configuration it rejects) or is not wired yet; the run records that as the configuration's
/// failure. rio, vio, radvio and rrxio run rvio::estimator::Odometry (src/pipeline/estimator_run.cpp),
/// imu the strapdown integration.
/// `settings` (e.g. a perturbed radar rotation prior) apply to every estimator configuration.
std::unique_ptr<ConfigurationRun> makeConfigurationRun(const std::string& name,
                                                       const DatasetCalibration& calibration,
                                                       const EstimatorSettings& settings = {});

/// The estimator settings of configuration `name` (rio, vio, radvio, rrxio) in the harness: the
/// preset (OdometryConfig::preset), then what the harness sets: the calibration's camera
/// intrinsics and extrinsics, the radar prior (radarPrior), the Doppler noise variance σ² from
/// the radar's stated doppler_noise_std_mps (none stated: the estimator's default) and the
/// radar's Doppler limit v_max_mps for the aliasing guard; then settings.overrides, which win.
/// Throws config::ConfigError for a bad override.
estimator::OdometryConfig harnessOdometryConfig(const std::string& name,
                                                       const DatasetCalibration& calibration,
                                                       const EstimatorSettings& settings);

/// The strapdown stand-in: p, v, q integrated from the IMU (trapezoidal on the body rates, mean
/// specific force over the interval), started at rest with roll and pitch from the first second's
/// mean specific force, yaw 0, at the origin. One pose per IMU sample.
std::unique_ptr<ConfigurationRun> makeStrapdownRun();

}  // namespace rvio::sim
