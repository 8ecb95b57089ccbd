#include "rvio/sim/world/simulation.h"

#include <cmath>
#include <stdexcept>

namespace rvio::sim {

double FlightStats::rmsPositionError() const {
  return steps ? std::sqrt(sum_sq_position_error / static_cast<double>(steps)) : 0.0;
}

PeriodicSensor::PeriodicSensor(std::string name, TimeNs period_ns, TimeNs offset_ns)
    : name_(std::move(name)), period_ns_(period_ns), offset_ns_(offset_ns) {
  if (period_ns_ <= 0) throw std::invalid_argument(name_ + ": sample period must be > 0");
}

void PeriodicSensor::sample(const WorldSnapshot& snapshot) {
  measure(snapshot, index_);
  ++index_;
}

Simulation::Simulation(std::shared_ptr<const WorldModel> world,
                       std::shared_ptr<const Trajectory> trajectory, const ControllerGains& gains)
    : world_(std::move(world)),
      trajectory_(std::move(trajectory)),
      controller_(world_->quadrotor(), gains),
      data_(makeData(world_->model())) {
  // at rest at the start of the trajectory
  const TrajectoryPoint start = trajectory_->at(0);
  mjtNum* qpos = data_->qpos + world_->quadQposAdr();
  for (int k = 0; k < 3; ++k) qpos[k] = start.p_I[k];
  qpos[3] = std::cos(start.yaw / 2);
  qpos[4] = 0.0;
  qpos[5] = 0.0;
  qpos[6] = std::sin(start.yaw / 2);
  snapshot_.world = world_.get();
  snapshot_.model = world_->model();
  snapshot_.data = data_.get();
}

Sensor& Simulation::addSensor(std::unique_ptr<Sensor> sensor) {
  if (!sensor) throw std::invalid_argument("Simulation::addSensor: null sensor");
  sensors_.push_back(std::move(sensor));
  return *sensors_.back();
}

void Simulation::processStep() {
  const mjModel* m = world_->model();
  mjData* d = data_.get();
  // 1. positions and velocities at t
  mj_step1(m, d);
  // 2. control from ground truth (the accelerations are not needed, so stale qacc is harmless)
  const TrajectoryPoint ref = trajectory_->at(t_ns_);
  const ControlOutput u = controller_.compute(readBodyTruth(*world_, d, t_ns_), ref);
  for (int k = 0; k < 4; ++k) d->ctrl[world_->thrustActuatorIds()[k]] = u.thrusts_n[k];
  // 3. forces and accelerations at t
  mj_forwardSkip(m, d, mjSTAGE_VEL, 0);
  // 4. snapshot
  snapshot_.truth = readBodyTruth(*world_, d, t_ns_);
  snapshot_.step_index = stats_.steps;
  const double err = (snapshot_.truth.p_IB_I - ref.p_I).norm();
  stats_.max_position_error_m = std::max(stats_.max_position_error_m, err);
  stats_.sum_sq_position_error += err * err;
  stats_.saturated_steps += u.saturated ? 1 : 0;
  ++stats_.steps;
  // 5. sensors
  for (auto& s : sensors_) s->onPhysicsStep(snapshot_);
  for (auto& s : sensors_) {
    while (s->nextSampleTime() <= t_ns_) {
      const TimeNs before = s->nextSampleTime();
      s->sample(snapshot_);
      if (s->nextSampleTime() <= before) {
        throw std::logic_error("sensor " + s->name() + " did not advance its sample time");
      }
    }
  }
}

void Simulation::runUntil(TimeNs t_end_ns) {
  const mjModel* m = world_->model();
  while (true) {
    if (!processed_) {
      processStep();
      processed_ = true;
    }
    if (t_ns_ + world_->stepNs() > t_end_ns) return;
    // 6. integrate to t + dt
    mj_Euler(m, data_.get());
    t_ns_ += world_->stepNs();
    processed_ = false;
  }
}

}  // namespace rvio::sim
