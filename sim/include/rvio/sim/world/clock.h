// The lockstep clock: physics, control and every sensor advance on one integer-nanosecond clock.
//
// One physics step at time t (state at t), in this order:
//   1. mj_step1                      positions, velocities at t (xpos, cvel, ...)
//   2. controller                    rotor thrusts from ground truth and the trajectory at t
//   3. mj_forwardSkip(VEL)           actuator forces and accelerations at t (qacc)
//   4. snapshot                      WorldSnapshot{truth at t, mjModel, mjData}
//   5. sensors                       every sensor's onPhysicsStep(snapshot), in the order they were
//                                    added; then sample(snapshot) for each sensor whose
//                                    nextSampleTime() <= t (repeated while it stays <= t)
//   6. mj_Euler                      integrate to t + step_ns
// Together 1, 3 and 6 are exactly mj_step. The clock stops after step 5 at t_end, so the last
// samples see the state at t_end.
//
// Plugging a sensor in (camera, radar, ground-truth logger, ...): derive from Sensor, give it an
// output callback of your own, and Simulation::addSensor() it. Sample times should be multiples of
// the physics step: a time between two steps is served at the next step, and the sensor must
// stamp its message with snapshot.truth.t_ns (or with its own convention, e.g. frame start =
// mid-chirp − chirp/2). Sensors are called in time order, so their callbacks together form one
// time-ordered message stream.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rvio/sim/world/truth.h"

namespace rvio::sim {

inline constexpr TimeNs kNever = std::numeric_limits<TimeNs>::max();

class Sensor {
 public:
  virtual ~Sensor() = default;
  /// For logs and errors, e.g. "imu0".
  virtual std::string name() const = 0;
  /// Absolute time of the next measurement (ns since the start of the flight); kNever when done.
  virtual TimeNs nextSampleTime() const = 0;
  /// Called at every physics step before any sample() of that step (e.g. sub-step averaging).
  virtual void onPhysicsStep(const WorldSnapshot& snapshot) {}
  /// Takes the measurement due at nextSampleTime() <= snapshot.truth.t_ns and advances
  /// nextSampleTime().
  virtual void sample(const WorldSnapshot& snapshot) = 0;
};

/// A sensor at a fixed rate whose samples are k·period_ns, k = 0, 1, ...; derived classes
/// implement measure(). Covers the IMU, ground truth, camera and radar frame clocks.
class PeriodicSensor : public Sensor {
 public:
  PeriodicSensor(std::string name, TimeNs period_ns, TimeNs offset_ns = 0);
  std::string name() const override { return name_; }
  TimeNs nextSampleTime() const override { return offset_ns_ + index_ * period_ns_; }
  void sample(const WorldSnapshot& snapshot) final;
  TimeNs periodNs() const { return period_ns_; }

 protected:
  /// Measurement number `index` (0, 1, ...) taken at snapshot.truth.t_ns.
  virtual void measure(const WorldSnapshot& snapshot, uint64_t index) = 0;

 private:
  std::string name_;
  TimeNs period_ns_, offset_ns_;
  uint64_t index_ = 0;
};

}  // namespace rvio::sim
