// Everything the estimator does with a radar scan, for every configuration:
//   kDopplerPerPoint (rio, radvio): per-point Doppler IEKF updates (doppler_update.h), the
//       accepted points go into the voxel map in the world frame with the updated state, and the
//       map initialises the distance of new features (voxel_map.h);
//   kEgoVelocity (rrxio): REVE ego-velocity (ego_velocity.h) turned into a body velocity
//       v_B = R_BR v_R − (ω̄ − b_g) × p_BR_B and fused as one 3-D update, r = v_B − v_meas,
//       H = I on δv_B, R = P_B, gated at χ² 9.0 (3 DoF), with fixed radar extrinsics;
//   kOff (vio).
// The filter must be propagated to measurementTime(scan) (the mid-chirp time) first, and
// ω̄ is the raw gyro interpolated there. (RRxIO stamps its velocity at scan + 10 ms and averages
// the gyro over the 20 ms after the scan; the mid-chirp time is the same instant for the TI
// radar's 18.4 ms chirp, and it is what the Doppler refers to.)
// Docs: docs/estimator.md ("Radar fusion").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rvio/config/yaml_config.h"
#include "rvio/estimator/radar/doppler_update.h"
#include "rvio/estimator/radar/ego_velocity.h"
#include "rvio/estimator/radar/extrinsics_excitation.h"
#include "rvio/estimator/radar/voxel_map.h"
#include "rvio/estimator/update/iekf_update.h"

namespace rvio::estimator::radar {

enum class RadarMode { kOff, kDopplerPerPoint, kEgoVelocity };

std::string toString(RadarMode mode);

struct RadarFusionConfig {
  RadarMode mode = RadarMode::kDopplerPerPoint;
  DopplerUpdateConfig doppler;
  EgoVelocityConfig ego_velocity;
  double velocity_chi2_gate = 9.0;  ///< MahalanobisThVel of RRxIO
  /// Radar lever arm and rotation in the state (random walk and initial covariance live in the
  /// filter's ProcessNoise/InitialCovariance: 1e-8, 1e-4 m², 1e-2 rad²). Off: fixed prior.
  bool estimate_extrinsics = true;
  /// With estimate_extrinsics: which scans may move them (extrinsics_excitation.h).
  ExtrinsicsExcitationConfig extrinsics_excitation;
  bool voxel_depth_init = true;  ///< insert inliers in the voxel map, initialise feature depth
  /// A voxel-initialised feature's Var(ρ) = factor · ρ², its own key (not the fallback's).
  /// RadVIO's value is 0.5 (its ROVIO base 0.5 times featureCovScaleFactor 1.0); the default is
  /// the fallback's 4 (docs/results/2026-12-15-voxel-depth-variance.md).
  double voxel_depth_inv_distance_var_factor = 4.0;
  VoxelMapConfig voxel_map;
  /// Prune the map only after the body moved this far since the last pruning: a pass over every
  /// voxel each scan (as RadVIO does) costs more than the Doppler updates of a scan.
  double prune_stride_m = 0.5;

  /// The radar part of the named configuration: "rio", "vio", "radvio" or "rrxio".
  /// Throws std::invalid_argument for any other name, listing the allowed ones.
  static RadarFusionConfig preset(const std::string& name);
};

/// Reads a `radar` YAML section over `config` (keys are optional; unknown keys are issues).
void readRadarFusionConfig(config::MapReader& reader, RadarFusionConfig& config);

/// What one scan did.
struct RadarScanReport {
  bool processed = false;                       ///< false for kOff
  DopplerScanStats doppler;                     ///< kDopplerPerPoint
  EgoVelocityEstimate ego_velocity;             ///< kEgoVelocity
  std::optional<UpdateStatus> velocity_update;  ///< kEgoVelocity, when the estimate was usable
  int voxels_pruned = 0;
};

/// Totals over a run, for the health report.
struct RadarCounters {
  long scans = 0;
  long points = 0;
  long points_accepted = 0;
  long points_gated = 0;
  long points_filtered = 0;
  long points_failed = 0;
  long scans_gate_recovered = 0;   ///< scans the lock-out recovery fused ungated
  long scans_extrinsics_held = 0;  ///< scans the excitation gate held the extrinsics for
  long ego_velocity_rejected = 0;  ///< scans whose ego-velocity was not usable
  long velocity_updates_accepted = 0;
  long velocity_updates_rejected = 0;  ///< gated or failed
};

class RadarFusion {
 public:
  /// `radar_prior`: q_BR, p_BR_B used when the extrinsics are not in the state.
  RadarFusion(RadarFusionConfig config, SensorExtrinsics radar_prior);

  TimeNs measurementTime(const RadarScan& scan) const { return scan.midChirpNs(); }

  /// Fuses one scan into x (already propagated to measurementTime(scan)).
  RadarScanReport update(FilterState& x, const RadarScan& scan, const Eigen::Vector3d& omega_bar_B);

  /// Initial distances of new features at `pixels` from the voxel map, using the camera pose of
  /// x; nullopt entries (and all entries when voxel_depth_init is off) fall back to the median.
  std::vector<std::optional<double>> featureDistances(const std::vector<Eigen::Vector2d>& pixels,
                                                      const PinholeIntrinsics& camera,
                                                      const FilterState& x);

  /// The same for one new feature with unit bearing `bearing_C` (radvio's initial feature distances).
  /// Queries at one state time share the voxel footprints (computed once per detection round).
  std::optional<double> featureDistance(const FilterState& x,
                                        const Eigen::Vector3d& bearing_C,
                                        const PinholeIntrinsics& camera);

  const RadarFusionConfig& config() const { return config_; }
  const RadarCounters& counters() const { return counters_; }
  /// The report of the newest update() (for per-scan records: points, inliers, status).
  const RadarScanReport& lastReport() const { return last_report_; }
  const VoxelMap& voxelMap() const { return map_; }

 private:
  RadarScanReport updateScan(FilterState& x,
                             const RadarScan& scan,
                             const Eigen::Vector3d& omega_bar_B);
  void fuseEgoVelocity(FilterState& x,
                       const RadarScan& scan,
                       const Eigen::Vector3d& omega_bar_B,
                       RadarScanReport& report);
  int insertInliers(const FilterState& x, const RadarScan& scan, const std::vector<int>& inliers);

  RadarFusionConfig config_;
  SensorExtrinsics radar_prior_;
  VoxelMap map_;
  ExtrinsicsExcitationGate excitation_;
  RadarCounters counters_;
  RadarScanReport last_report_;
  std::optional<Eigen::Vector3d> last_prune_p_IB_I_;
  std::optional<VoxelDepthQuery> depth_query_;  // of the state time depth_query_t_ns_
  TimeNs depth_query_t_ns_ = 0;
};

}  // namespace rvio::estimator::radar
