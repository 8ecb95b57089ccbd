// The FMCW radar on the lockstep clock: sensors::RadarModel + MujocoRayCaster at the "radar0"
// mount, excluding the quadrotor's geom group 3.
//
// Timing: frame k starts at t_k and chirps for chirp_duration; the radial speeds refer to the
// middle. The clock serves the sensor at the physics step at or after k·period + chirp/2; the
// world is cast in that step's state and the scan is stamped t_k = t_step − chirp/2, so
// RadarScan::midChirpNs() is exactly the state's time.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "rvio/sensors/radar/radar_model.h"
#include "rvio/sim/world/clock.h"
#include "rvio/sim/world/mujoco_ray_caster.h"

namespace rvio::sim {

class RadarSensor : public PeriodicSensor {
 public:
  using Output = std::function<void(const RadarScan& scan, const sensors::RadarScanStats& stats)>;

  /// Extrinsics are world.mounts().radar0; `params` are validated (std::invalid_argument).
  RadarSensor(const WorldModel& world, const sensors::RadarParams& params, uint64_t seed,
              Output output, const std::string& name = "radar0");

  const sensors::RadarModel& model() const { return model_; }

 protected:
  void measure(const WorldSnapshot& snapshot, uint64_t index) override;

 private:
  sensors::RadarModel model_;
  Output output_;
  int quad_body_;
  std::unique_ptr<MujocoRayCaster> caster_;  // built at the first frame (static geoms read then)
};

/// Physics-step-aligned offset of the first mid-chirp sample: chirp/2 rounded up to a step.
TimeNs radarSampleOffsetNs(const sensors::RadarParams& params, TimeNs step_ns);

}  // namespace rvio::sim
