#include "rvio/sensors/imu/imu_params.h"

namespace rvio::sensors {

void readImuParams(config::MapReader& r, ImuParams& p) {
  using config::nonNegative;
  r.optional("name", p.name);
  r.optional("rate_hz", p.rate_hz, config::range(1.0, 10000.0));
  r.optional("accelerometer_noise_density", p.accelerometer_noise_density, nonNegative());
  r.optional("accelerometer_random_walk", p.accelerometer_random_walk, nonNegative());
  r.optional("gyroscope_noise_density", p.gyroscope_noise_density, nonNegative());
  r.optional("gyroscope_random_walk", p.gyroscope_random_walk, nonNegative());
  r.optional("accelerometer_turn_on_bias", p.accelerometer_turn_on_bias, nonNegative());
  r.optional("gyroscope_turn_on_bias", p.gyroscope_turn_on_bias, nonNegative());
  r.optional("noise", p.noise);
  r.optional("average_substeps", p.average_substeps);
  if (p.name.empty()) r.fail("name", "must not be empty");
  r.finish();
}

void writeImuParams(YAML::Emitter& out, const ImuParams& p) {
  out << YAML::Key << "name" << YAML::Value << p.name;
  out << YAML::Key << "rate_hz" << YAML::Value << p.rate_hz;
  out << YAML::Key << "accelerometer_noise_density" << YAML::Value << p.accelerometer_noise_density;
  out << YAML::Key << "accelerometer_random_walk" << YAML::Value << p.accelerometer_random_walk;
  out << YAML::Key << "gyroscope_noise_density" << YAML::Value << p.gyroscope_noise_density;
  out << YAML::Key << "gyroscope_random_walk" << YAML::Value << p.gyroscope_random_walk;
  out << YAML::Key << "accelerometer_turn_on_bias" << YAML::Value << p.accelerometer_turn_on_bias;
  out << YAML::Key << "gyroscope_turn_on_bias" << YAML::Value << p.gyroscope_turn_on_bias;
  out << YAML::Key << "noise" << YAML::Value << p.noise;
  out << YAML::Key << "average_substeps" << YAML::Value << p.average_substeps;
}

}  // namespace rvio::sensors
