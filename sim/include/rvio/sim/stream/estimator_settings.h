// What the harness changes in every configuration's estimator, beyond the sensors' calibration:
// the scenario's `estimator:` section, or radvio replay's options.
//
//   estimator:
//     radar_rotation_prior_error_deg: [0, 80, 0]   # rotation vector in the radar frame, degrees
//
// The estimator's radar rotation prior is then q̂_BR = q_BR ⊗ Exp(θ) (the perturbation on the right,
// about the radar's own axes, as every rotation perturbation here): [0, 80, 0] is the paper's
// "rotation prior perturbed by 80° about the radar y axis". The sensor itself, its calibration in a
// recording and the truth the figures compare with stay unperturbed.
//
// `overrides` (`--estimator-config FILE`, rvio/estimator/odometry_overrides.h) are applied
// last, over the preset and what the harness sets (harnessOdometryConfig, configuration_run.h).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>

#include "rvio/config/yaml_config.h"
#include "rvio/estimator/odometry_overrides.h"
#include "rvio/core/messages.h"

namespace rvio::sim {

struct EstimatorSettings {
  Eigen::Vector3d radar_rotation_prior_error_deg = Eigen::Vector3d::Zero();
  estimator::OdometryOverrides overrides;  ///< command line only, not in a scenario

  /// Overrides compare by their file.
  bool operator==(const EstimatorSettings& o) const {
    return radar_rotation_prior_error_deg == o.radar_rotation_prior_error_deg &&
           overrides.file == o.overrides.file;
  }
};

/// Reads the `estimator` map (every key optional; |θ| < 180°, finite).
void readEstimatorSettings(config::MapReader& section, EstimatorSettings& out);
/// Writes the body of the `estimator` map.
void writeEstimatorSettings(YAML::Emitter& out, const EstimatorSettings& settings);

/// "" when `error_deg` is an allowed rotation-prior error, else what is allowed (for options).
std::string checkRotationPriorError(const Eigen::Vector3d& error_deg);

/// The radar prior the estimators get: the true mount with its rotation perturbed as above.
SensorExtrinsics radarPrior(const SensorExtrinsics& T_BR, const EstimatorSettings& settings);

}  // namespace rvio::sim
