// Closed-loop flights of the MuJoCo quadrotor with the geometric controller on ground truth.
#include <gtest/gtest.h>

#include "rvio/scenes/scene.h"
#include "rvio/sim/world/simulation.h"

namespace rvio::sim {
namespace {

std::shared_ptr<const WorldModel> flatWorld() {
  scenes::SceneSpec spec;
  spec.type = "flat";
  return std::make_shared<const WorldModel>(scenes::generateScene(spec), QuadrotorParams{},
                                            SensorMounts{});
}

// Records the largest distance from a point at every physics step.
class DistanceProbe : public Sensor {
 public:
  explicit DistanceProbe(Eigen::Vector3d p) : p_(p) {}
  std::string name() const override { return "probe"; }
  TimeNs nextSampleTime() const override { return kNever; }
  void onPhysicsStep(const WorldSnapshot& s) override {
    max_ = std::max(max_, (s.truth.p_IB_I - p_).norm());
    ++steps_;
    last_t_ = s.truth.t_ns;
  }
  void sample(const WorldSnapshot&) override {}
  Eigen::Vector3d p_;
  double max_ = 0;
  uint64_t steps_ = 0;
  TimeNs last_t_ = -1;
};

TEST(Flight, HoverHoldsSetpointWithin5cmFor10s) {
  const Eigen::Vector3d setpoint(1.0, -2.0, 1.5);
  WaypointTrajectoryOptions opt;
  opt.yaw_mode = YawMode::kFixed;
  opt.yaw_rad = 0.7;
  auto traj = std::make_shared<const WaypointTrajectory>(std::vector<Eigen::Vector3d>{setpoint}, opt);
  Simulation sim(flatWorld(), traj);
  auto& probe = sim.add(std::make_unique<DistanceProbe>(setpoint));
  sim.runUntil(10 * kNsPerSecond);
  EXPECT_EQ(probe.steps_, 10001u);  // t = 0, 1 ms, ..., 10 s
  EXPECT_EQ(probe.last_t_, 10 * kNsPerSecond);
  EXPECT_LT(probe.max_, 0.05);
  // the yaw is held too
  const Eigen::Quaterniond q = sim.lastSnapshot().truth.q_IB;
  EXPECT_NEAR(2 * std::atan2(q.z(), q.w()), 0.7, 1e-3);
}

TEST(Flight, FigureEightAt5mpsTrackedBelow20cmRms) {
  WaypointTrajectoryOptions opt;
  opt.max_speed_mps = 5.0;
  opt.hold_s = 1.0;
  auto traj = std::make_shared<const WaypointTrajectory>(
      figureEightWaypoints(Eigen::Vector3d(0, 0, 2), 20.0, 10.0, 1.0, 2), opt);
  Simulation sim(flatWorld(), traj);
  sim.runUntil(traj->durationNs());
  EXPECT_LT(sim.stats().rmsPositionError(), 0.2);
  EXPECT_EQ(sim.stats().saturated_steps, 0u);
  std::printf("figure-eight %.1f s: RMS %.4f m, max %.4f m\n", nsToSeconds(traj->durationNs()),
              sim.stats().rmsPositionError(), sim.stats().max_position_error_m);
}

TEST(Flight, StraightLineAt12mps) {
  WaypointTrajectoryOptions opt;
  opt.max_speed_mps = 12.0;
  auto traj = std::make_shared<const WaypointTrajectory>(
      std::vector<Eigen::Vector3d>{{-40, 0, 2}, {0, 5, 3}, {40, 0, 2}}, opt);
  Simulation sim(flatWorld(), traj);
  double vmax = 0;
  for (TimeNs t = 0; t <= traj->durationNs(); t += 100'000'000) {
    sim.runUntil(t);
    vmax = std::max(vmax, sim.lastSnapshot().truth.v_I.norm());
  }
  EXPECT_GT(vmax, 11.5);
  EXPECT_LT(sim.stats().rmsPositionError(), 0.3);
}

}  // namespace
}  // namespace rvio::sim
