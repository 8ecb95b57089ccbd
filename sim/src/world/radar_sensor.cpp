#include "rvio/sim/world/radar_sensor.h"

#include <cmath>

#include "rvio/sim/world/world.h"

namespace rvio::sim {

TimeNs radarSampleOffsetNs(const sensors::RadarParams& params, TimeNs step_ns) {
  const TimeNs half = static_cast<TimeNs>(std::llround(params.chirpDurationNs() / 2));
  return (half + step_ns - 1) / step_ns * step_ns;
}

RadarSensor::RadarSensor(const WorldModel& world, const sensors::RadarParams& params,
                         uint64_t seed, Output output, const std::string& name)
    : PeriodicSensor(name, (params.validate(), static_cast<TimeNs>(std::llround(params.framePeriodNs()))),
                     radarSampleOffsetNs(params, world.stepNs())),
      model_(params, world.mounts().radar0, seed, name),
      output_(std::move(output)),
      quad_body_(world.quadBodyId()) {}

void RadarSensor::measure(const WorldSnapshot& snapshot, uint64_t index) {
  if (!caster_) {
    MujocoRayCasterOptions options;  // groups 0..2: the quadrotor (group 3) is invisible
    options.exclude_body = quad_body_;
    caster_ = std::make_unique<MujocoRayCaster>(snapshot.model, snapshot.data, options);
  }
  caster_->setData(snapshot.data);
  sensors::BodyMotion motion;
  motion.q_IB = snapshot.truth.q_IB;
  motion.p_IB_I = snapshot.truth.p_IB_I;
  motion.v_IB_I = snapshot.truth.v_I;
  motion.w_IB_B = snapshot.truth.omega_B;
  const TimeNs half = static_cast<TimeNs>(std::llround(model_.params().chirpDurationNs() / 2));
  sensors::RadarScanStats stats;
  const RadarScan scan = model_.scan(snapshot.truth.t_ns - half, index, motion, *caster_, &stats);
  if (output_) output_(scan, stats);
}

}  // namespace rvio::sim
