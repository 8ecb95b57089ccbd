// The paper's four configurations, one library with different settings, selected by name:
//   rio     images off, per-point Doppler, radar extrinsics estimated
//   vio     radar off (ROVIO)
//   radvio  both, per-point Doppler, radar extrinsics estimated, radar voxel-map depth init
//   rrxio   images + REVE ego-velocity fused as one 3-D velocity (χ² 9.0), radar extrinsics fixed
// Every other setting (vision, noise, initial covariances) is the same for all four, as in the
// paper's evaluation. makeOdometry() builds the Estimator and installs the radar handler and the
// depth hook of the configuration.
//
// YAML (loadOdometryConfig): `configuration: <name>` picks the preset, then the estimator keys
// (estimator_config.h) and a `radar:` section (readRadarFusionConfig) override it.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "rvio/estimator/estimator.h"
#include "rvio/estimator/radar/radar_fusion.h"

namespace rvio::estimator::radar {

struct OdometryConfig {
  std::string name = "radvio";
  EstimatorConfig estimator;
  RadarFusionConfig radar;

  /// Throws std::invalid_argument for an unknown name (listing rio, vio, radvio, rrxio).
  static OdometryConfig preset(const std::string& name);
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

/// An estimator with its radar fusion (shared with the installed handlers).
struct Odometry {
  Estimator estimator;
  std::shared_ptr<RadarFusion> radar;
};

/// Builds the estimator of `config` with the radar handler and (radvio) the depth hook installed.
Odometry makeOdometry(const OdometryConfig& config);

/// Installs `fusion` on an existing estimator: its radar handler (mid-chirp gyro, update,
/// counters) and, when voxel_depth_init, the depth initializer of new features.
/// Called after every fused scan with its report (for logs and figures); may be empty.
using RadarScanObserver = std::function<void(const RadarScan&, const RadarScanReport&)>;

void attachRadarFusion(Estimator& estimator,
                       const std::shared_ptr<RadarFusion>& fusion,
                       RadarScanObserver observer = {});

}  // namespace rvio::estimator::radar
