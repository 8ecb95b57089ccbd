#include "rvio/sim/sensor_settings.h"

namespace rvio::sim {

void readSensorSettings(config::MapReader& r, SensorSettings& out, SensorMounts& mounts) {
  config::MapReader imu = r.map("imu");
  sensors::readImuParams(imu, out.imu);
  r.finish();
}

void writeSensorSettings(YAML::Emitter& out, const SensorSettings& s, const SensorMounts& mounts) {
  out << YAML::Key << "imu" << YAML::Value << YAML::BeginMap;
  sensors::writeImuParams(out, s.imu);
  out << YAML::EndMap;
}

}  // namespace rvio::sim
