// The `quadrotor` and `controller` sections.
#include "rvio/core/conventions.h"
#include "scenario_sections.h"

namespace rvio::sim {

void readQuadrotorParams(config::MapReader& r, QuadrotorParams& q) {
  r.optional("mass_kg", q.mass_kg, config::range(0.05, 50.0));
  Eigen::Vector3d inertia = q.inertia_kgm2;
  if (r.optional("inertia_kgm2", inertia)) {
    if (!(inertia.minCoeff() > 0)) {
      r.fail("inertia_kgm2", "must be 3 principal moments > 0 [Ixx, Iyy, Izz]");
    } else {
      q.inertia_kgm2 = inertia;
    }
  }
  r.optional("arm_length_m", q.arm_length_m, config::range(0.02, 2.0));
  r.optional("max_thrust_n", q.max_thrust_n, config::positive());
  r.optional("yaw_moment_coefficient_m", q.yaw_moment_coefficient_m, config::range(1e-4, 0.5));
  if (4 * q.max_thrust_n < 1.2 * q.mass_kg * kGravity) {
    r.fail("max_thrust_n", "is too small: 4 rotors must lift at least 1.2 times the weight (" +
                               std::to_string(1.2 * q.mass_kg * kGravity / 4) + " N each)");
  }
  r.finish();
}

void writeQuadrotorParams(YAML::Emitter& out, const QuadrotorParams& q) {
  out << YAML::Key << "mass_kg" << YAML::Value << q.mass_kg;
  out << YAML::Key << "inertia_kgm2" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << q.inertia_kgm2.x() << q.inertia_kgm2.y() << q.inertia_kgm2.z() << YAML::EndSeq;
  out << YAML::Key << "arm_length_m" << YAML::Value << q.arm_length_m;
  out << YAML::Key << "max_thrust_n" << YAML::Value << q.max_thrust_n;
  out << YAML::Key << "yaw_moment_coefficient_m" << YAML::Value << q.yaw_moment_coefficient_m;
}

void readControllerGains(config::MapReader& r, ControllerGains& g) {
  r.optional("position_natural_frequency", g.position_natural_frequency, config::range(0.1, 50.0));
  r.optional("attitude_natural_frequency", g.attitude_natural_frequency, config::range(1.0, 200.0));
  r.optional("damping_ratio", g.damping_ratio, config::range(0.1, 5.0));
  r.finish();
}

void writeControllerGains(YAML::Emitter& out, const ControllerGains& g) {
  out << YAML::Key << "position_natural_frequency" << YAML::Value << g.position_natural_frequency;
  out << YAML::Key << "attitude_natural_frequency" << YAML::Value << g.attitude_natural_frequency;
  out << YAML::Key << "damping_ratio" << YAML::Value << g.damping_ratio;
}

}  // namespace rvio::sim
