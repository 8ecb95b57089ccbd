// The `sensors.radar` section of a scenario: the FMCW model's parameters (RadarParams keys, see
// radar_params.h) plus where the radar sits on the body and whether it runs.
//
//   sensors:
//     radar:
//       enabled: true               # false: no radar in the run
//       p_BR_B: [0.10, 0.0, -0.03]  # radar origin in the body (IMU) frame, m
//       rpy_BR_deg: [0, 0, 0]       # R_BR = Rz(yaw) Ry(pitch) Rx(roll); R: x boresight, z up
//       v_max_mps: 3.995            # ... any RadarParams key
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include "rvio/config/yaml_config.h"
#include "rvio/core/messages.h"
#include "rvio/sensors/radar/radar_params.h"

namespace rvio::sensors {

struct RadarSettings {
  bool enabled = true;
  RadarParams params;
  Eigen::Vector3d p_BR_B{0.10, 0.0, -0.03};
  Eigen::Vector3d rpy_BR_deg = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw

  /// q_BR from rpy_BR_deg and p_BR_B.
  SensorExtrinsics extrinsics() const;
  /// Reads the section (every problem to the reader's diagnostics) and calls reader.finish().
  void read(config::MapReader& reader);
  /// Writes the body of the section (all keys, effective values).
  void write(YAML::Emitter& out) const;
};

}  // namespace rvio::sensors
