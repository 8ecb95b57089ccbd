#include "rvio/sim/harness/sensor_settings.h"

namespace rvio::sim {

void readSensorSettings(config::MapReader& r, SensorSettings& out, SensorMounts& mounts) {
  config::MapReader imu = r.map("imu");
  sensors::readImuParams(imu, out.imu);
  // camera / radar: a map of settings, or the word "off"
  const auto isOff = [&r](const std::string& key) {
    const YAML::Node n = r.raw(key);
    return n.IsDefined() && n.IsScalar() && n.Scalar() == "off";
  };
  if (isOff("camera")) {
    out.camera.reset();
  } else {
    config::MapReader camera = r.map("camera");
    out.camera = sensors::CameraSettings::read(camera);
  }
  if (out.camera) {
    mounts.cam0 = out.camera->extrinsics();
    mounts.cam0_fovy_deg = out.camera->fovyDeg();
    mounts.cam0_width = out.camera->width;
    mounts.cam0_height = out.camera->height;
  }
  config::MapReader radar = r.map("radar");
  out.radar.read(radar);
  mounts.radar0 = out.radar.extrinsics();
  r.finish();
}

void writeSensorSettings(YAML::Emitter& out, const SensorSettings& s, const SensorMounts& mounts) {
  out << YAML::Key << "imu" << YAML::Value << YAML::BeginMap;
  sensors::writeImuParams(out, s.imu);
  out << YAML::EndMap;
  out << YAML::Key << "camera" << YAML::Value;
  if (!s.camera) {
    out << "off";
  } else {  // every key with its effective value
    out << YAML::BeginMap;
    s.camera->write(out);
    out << YAML::EndMap;
  }
  out << YAML::Key << "radar" << YAML::Value << YAML::BeginMap;
  s.radar.write(out);
  out << YAML::EndMap;
}

}  // namespace rvio::sim
