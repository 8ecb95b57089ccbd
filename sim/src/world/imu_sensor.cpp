#include "rvio/sim/world/imu_sensor.h"

#include <cmath>
#include <stdexcept>

namespace rvio::sim {

TimeNs ratePeriodNs(double rate_hz, const std::string& what) {
  const double period = 1e9 / rate_hz;
  if (!(rate_hz > 0) || std::abs(period - std::round(period)) > 1e-6) {
    throw std::invalid_argument(what + ": 1e9 / rate must be a whole number of nanoseconds");
  }
  return static_cast<TimeNs>(std::llround(period));
}

ImuSensor::ImuSensor(const sensors::ImuParams& params, uint64_t seed, Sink sink)
    : PeriodicSensor(params.name, ratePeriodNs(params.rate_hz, params.name)),
      params_(params),
      noise_(params, seed),
      sink_(std::move(sink)) {}

void ImuSensor::onPhysicsStep(const WorldSnapshot& s) { averager_.add(s.truth.f_B, s.truth.omega_B); }

void ImuSensor::measure(const WorldSnapshot& s, uint64_t index) {
  ImuOutput out;
  const sensors::ImuReading mean = averager_.take();
  if (params_.average_substeps) {
    out.ideal = mean;
  } else {
    out.ideal.f_B = s.truth.f_B;
    out.ideal.omega_B = s.truth.omega_B;
  }
  out.measured = noise_.apply(s.truth.t_ns, index, out.ideal);
  out.accelerometer_bias = noise_.accelerometerBias();
  out.gyroscope_bias = noise_.gyroscopeBias();
  if (sink_) sink_(out);
}

TruthRecorder::TruthRecorder(double rate_hz, Sink sink)
    : PeriodicSensor("groundtruth", ratePeriodNs(rate_hz, "groundtruth")), sink_(std::move(sink)) {}

}  // namespace rvio::sim
