#include "rvio/sensors/radar/radar_settings.h"

#include <Eigen/Geometry>
#include <cmath>

namespace rvio::sensors {

namespace {
void writeVector(YAML::Emitter& out, const char* key, const Eigen::Vector3d& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y()
      << v.z() << YAML::EndSeq;
}
}  // namespace

SensorExtrinsics RadarSettings::extrinsics() const {
  const Eigen::Vector3d rpy = rpy_BR_deg * (M_PI / 180.0);
  SensorExtrinsics e;
  e.q_BS = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
  e.p_BS_B = p_BR_B;
  return e;
}

void RadarSettings::read(config::MapReader& r) {
  r.optional("enabled", enabled);
  r.optional("p_BR_B", p_BR_B);
  r.optional<Eigen::Vector3d>("rpy_BR_deg", rpy_BR_deg, [](const Eigen::Vector3d& v) {
    return v.allFinite() && v.cwiseAbs().maxCoeff() <= 360.0 ? std::string()
                                                              : std::string("angles in [-360, 360]");
  });
  if (!p_BR_B.allFinite() || p_BR_B.norm() > 10.0) r.fail("p_BR_B", "must be finite, within 10 m");
  params.read(r);
  r.finish();
}

void RadarSettings::write(YAML::Emitter& out) const {
  out << YAML::Key << "enabled" << YAML::Value << enabled;
  writeVector(out, "p_BR_B", p_BR_B);
  writeVector(out, "rpy_BR_deg", rpy_BR_deg);
  params.write(out);
}

}  // namespace rvio::sensors
