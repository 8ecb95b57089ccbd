// Settings of the IMU model, in Kalibr's continuous-time terms (the "IMU Noise Model" page of the
// Kalibr wiki). Defaults: a VectorNav VN100 at 200 Hz (SPEC §3).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "rvio/config/yaml_config.h"

namespace rvio::sensors {

struct ImuParams {
  std::string name = "imu0";  ///< keys the random streams: "<name>.gyroscope.white", ...
  double rate_hz = 200.0;     ///< output rate (Kalibr: update_rate)
  double accelerometer_noise_density = 1.4e-3;  ///< σ_a,  m/s²/√Hz
  double accelerometer_random_walk = 8.5e-5;    ///< σ_ba, m/s³/√Hz
  double gyroscope_noise_density = 5.5e-5;      ///< σ_g,  rad/s/√Hz
  double gyroscope_random_walk = 1.7e-6;        ///< σ_bg, rad/s²/√Hz
  /// Standard deviations of the turn-on biases b(0), per axis (VN100 class: a few mg, ~0.03°/s).
  double accelerometer_turn_on_bias = 0.02;  ///< m/s²
  double gyroscope_turn_on_bias = 5.0e-4;    ///< rad/s
  bool noise = true;             ///< false: ideal readings (no noise, no biases)
  bool average_substeps = true;  ///< mean of the physics sub-steps of each period, else a point sample
};

/// Reads the keys of an `imu` section into `params` (absent keys keep their values), recording
/// every problem in the reader's diagnostics.
void readImuParams(config::MapReader& section, ImuParams& params);
/// Writes every key of `params` as the body of a YAML map (for the effective config).
void writeImuParams(YAML::Emitter& out, const ImuParams& params);

}  // namespace rvio::sensors
