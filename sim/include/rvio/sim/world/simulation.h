// One flight: the world (Model), its mjData (Data), the trajectory, the controller and the sensors
// on the lockstep clock of clock.h.
#pragma once

#include <memory>
#include <vector>

#include "rvio/sim/world/clock.h"
#include "rvio/sim/world/controller.h"
#include "rvio/sim/world/trajectory.h"
#include "rvio/sim/world/world.h"

namespace rvio::sim {

/// Counters of one flight (recoverable faults are counted, never thrown).
struct FlightStats {
  uint64_t steps = 0;
  uint64_t saturated_steps = 0;  ///< steps where a rotor thrust was clamped
  double max_position_error_m = 0.0;
  double sum_sq_position_error = 0.0;  ///< Σ |p − p_d|² over steps
  double rmsPositionError() const;
};

class Simulation {
 public:
  /// The quadrotor starts at rest at the trajectory's start point with its start yaw.
  Simulation(std::shared_ptr<const WorldModel> world, std::shared_ptr<const Trajectory> trajectory,
             const ControllerGains& gains = {});
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Adds a sensor (order of addition = order of calls within a step); returns it.
  Sensor& addSensor(std::unique_ptr<Sensor> sensor);
  template <class S>
  S& add(std::unique_ptr<S> sensor) {
    S& ref = *sensor;
    addSensor(std::move(sensor));
    return ref;
  }

  /// Processes every step with t <= t_end_ns (sensors see the state of the last one); the clock
  /// stays there, so consecutive calls continue the same flight.
  void runUntil(TimeNs t_end_ns);

  TimeNs now() const { return t_ns_; }
  const WorldModel& world() const { return *world_; }
  const mjData* data() const { return data_.get(); }
  const Trajectory& trajectory() const { return *trajectory_; }
  const FlightStats& stats() const { return stats_; }
  /// The snapshot of the last processed step (valid after the first runUntil).
  const WorldSnapshot& lastSnapshot() const { return snapshot_; }

 private:
  void processStep();  // steps 1-5 of clock.h at t_ns_

  std::shared_ptr<const WorldModel> world_;
  std::shared_ptr<const Trajectory> trajectory_;
  GeometricController controller_;
  MjDataPtr data_;
  std::vector<std::unique_ptr<Sensor>> sensors_;
  TimeNs t_ns_ = 0;
  bool processed_ = false;  ///< steps 1-5 done at t_ns_, integration pending
  WorldSnapshot snapshot_;
  FlightStats stats_;
};

}  // namespace rvio::sim
