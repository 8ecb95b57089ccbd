// The `sensors` section of a scenario: one settings struct per sensor, each read by its own
// function in its own file (sensors::readImuParams for `imu`). To add a sensor: add its struct
// here, its key to readSensorSettings()/writeSensorSettings() in src/scenario/sensor_settings.cpp,
// and its reader beside the sensor model. A reader may also place the sensor on the body by
// setting the scenario's SensorMounts (camera and radar extrinsics).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>

#include "rvio/config/yaml_config.h"
#include "rvio/sensors/camera/camera_settings.h"
#include "rvio/sensors/imu/imu_params.h"
#include "rvio/sensors/radar/radar_settings.h"
#include "rvio/sim/world/quadrotor.h"

namespace rvio::sim {

struct SensorSettings {
  sensors::ImuParams imu;
  /// `camera: {...}` (CameraSettings::read) or `camera: off`; absent: the default camera.
  /// The reader also mounts cam0 (extrinsics(), fovy, size) on the body.
  std::optional<sensors::CameraSettings> camera = sensors::CameraSettings{};
  sensors::RadarSettings radar;  ///< `radar: {...}` (radar_settings.h); mounts radar0
};

/// Reads the `sensors` map; every problem goes to the reader's diagnostics.
void readSensorSettings(config::MapReader& section, SensorSettings& out, SensorMounts& mounts);
/// Writes the body of the `sensors` map.
void writeSensorSettings(YAML::Emitter& out, const SensorSettings& settings,
                         const SensorMounts& mounts);

}  // namespace rvio::sim
