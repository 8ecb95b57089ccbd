// `radvio sim`: fly a scenario headless and write its run folder DIR/<name>/:
//
//   groundtruth.tum   t tx ty tz qx qy qz qw  (TUM: body pose in I, at groundtruth_rate_hz)
//   groundtruth.csv   t_s, p_IB_I (3), q_IB xyzw (4), v_B (3), omega_B (3), f_B (3)
//   imu.csv           t_s, acc_B (3, m/s²), gyr_B (3, rad/s)   the measured samples
//   imu_bias.csv      t_s, b_a (3), b_g (3)                     the true biases of each sample
//   radar.csv         t_s, x, y, z, v_r, snr_db   one row per detection (sensors/radar_io.h)
//   radar.yaml        radar extrinsics (q_BR, p_BR_B) and model parameters (chirp duration, ...)
//   config.yaml       the effective scenario (defaults filled, --seed applied)
//   manifest.json     seed, scenario hash, git commit, MuJoCo version, wall time, real-time factor
// and, when asked (SimOutputs), of the camera (camera_output.h):
//   cam0/<t_ns>.png, cam0.csv, camchain.yaml   --save-images
//   preview.png                                --preview (contact sheet of the run)
#pragma once

#include <string>

#include "rvio/sim/harness/scenario.h"

namespace rvio::sim {

struct SimRunInfo {
  std::string git_commit = "unknown";
  std::string command_line;
};

/// Optional outputs; the camera renders only if one of them asks (and sensors.camera is not off).
struct SimOutputs {
  bool save_images = false;
  bool preview = false;
};

struct SimRunSummary {
  std::string folder;
  double sim_duration_s = 0;
  double flight_wall_s = 0;     ///< the flight loop alone
  double total_wall_s = 0;      ///< model compilation, flight and writing
  double real_time_factor = 0;  ///< sim_duration_s / flight_wall_s
  uint64_t imu_samples = 0, groundtruth_samples = 0, camera_frames = 0;
  uint64_t radar_scans = 0, radar_points = 0;
  FlightStats stats;
};

/// Flies the scenario and writes DIR/<scenario.name>/; throws std::runtime_error naming a path
/// that cannot be written.
SimRunSummary runSimToFolder(const Scenario& scenario, const std::string& out_dir,
                             const SimRunInfo& info, const SimOutputs& outputs = {});

/// 64-bit FNV-1a of a text as 16 hex digits (the scenario hash of manifests).
std::string fnv1aHex(const std::string& text);

}  // namespace rvio::sim
