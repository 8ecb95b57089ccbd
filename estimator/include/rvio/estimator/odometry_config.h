// The paper's four configurations, one library with different settings, selected by name:
//   rio     images off, per-point Doppler, radar extrinsics estimated
//   vio     radar off (ROVIO)
//   radvio  both, per-point Doppler, radar extrinsics estimated, radar voxel-map depth init
//   rrxio   images + REVE ego-velocity fused as one 3-D velocity (χ² 9.0), radar extrinsics fixed
// Every other setting (vision, noise, initial covariances) is the same for all four, as in the
// paper's evaluation. Odometry (odometry.h) runs any of them.
//
// YAML (loadOdometryConfig): `configuration: <name>` picks the preset, then the estimator keys
// (estimator_config.h) and a `radar:` section (readRadarFusionConfig) override it.
#pragma once

#include <string>

#include "rvio/estimator/estimator_config.h"
#include "rvio/estimator/radar/radar_fusion.h"

namespace rvio::estimator {

struct OdometryConfig {
  std::string name = "radvio";
  EstimatorConfig estimator;
  radar::RadarFusionConfig radar;

  /// Throws std::invalid_argument for an unknown name (listing rio, vio, radvio, rrxio).
  static OdometryConfig preset(const std::string& name);
  /// The preset `name` with `estimator` as its estimator settings (vision on or off as the
  /// preset says).
  static OdometryConfig preset(const std::string& name, const EstimatorConfig& estimator);
  /// Applies the radar settings to the filter layout (radar block iff extrinsics are estimated).
  void syncFilterLayout();
};

/// Reads `configuration`, the estimator keys and `radar:`; finishes the reader.
void readOdometryConfig(config::MapReader& reader, OdometryConfig& out);
/// Reads the estimator keys and `radar:` over `out` (no `configuration`: it stays `out`'s) and
/// syncs the filter layout; finishes the reader.
void readOdometrySettings(config::MapReader& reader, OdometryConfig& out);
/// Loads a YAML file; throws config::ConfigError listing every problem.
OdometryConfig loadOdometryConfig(const std::string& path);

}  // namespace rvio::estimator
