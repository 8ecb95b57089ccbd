// Tests for sim/src/world/imu_sensor.cpp: the simulated IMU against ground truth on a real flight,
// noise off: the specific force is R_IBᵀ(a_I − g_I) and the gyro the body rate, checked against
// MuJoCo's own accelerometer and gyro.
#include <gtest/gtest.h>

#include "rvio/core/conventions.h"
#include "rvio/scenes/scene.h"
#include "rvio/sim/world/imu_sensor.h"
#include "rvio/sim/world/simulation.h"

namespace rvio::sim {
namespace {

std::unique_ptr<Simulation> figureEightFlight() {
  scenes::SceneSpec spec;
  spec.type = "flat";
  auto world = std::make_shared<const WorldModel>(scenes::generateScene(spec), QuadrotorParams{},
                                                  SensorMounts{});
  WaypointTrajectoryOptions opt;
  opt.max_speed_mps = 6.0;
  opt.hold_s = 0.5;
  auto traj = std::make_shared<const WaypointTrajectory>(
      figureEightWaypoints(Eigen::Vector3d(0, 0, 2), 16.0, 8.0, 2.0, 1), opt);
  return std::make_unique<Simulation>(world, traj);
}

// Per physics step: truth and MuJoCo's accelerometer/gyro sensor readings at the imu site.
struct StepLog : Sensor {
  std::string name() const override { return "log"; }
  TimeNs nextSampleTime() const override { return kNever; }
  void sample(const WorldSnapshot&) override {}
  void onPhysicsStep(const WorldSnapshot& s) override {
    truth.push_back(s.truth);
    mj_acc.emplace_back(s.data->sensordata[0], s.data->sensordata[1], s.data->sensordata[2]);
    mj_gyr.emplace_back(s.data->sensordata[3], s.data->sensordata[4], s.data->sensordata[5]);
  }
  std::vector<BodyTruth> truth;
  std::vector<Eigen::Vector3d> mj_acc, mj_gyr;
};

TEST(ImuKinematics, PointSampledIdealImuIsSpecificForceAndBodyRateOfGroundTruth) {
  auto sim = figureEightFlight();
  sensors::ImuParams p;
  p.noise = false;
  p.average_substeps = false;
  std::vector<ImuOutput> out;
  sim->add(std::make_unique<ImuSensor>(p, 1, [&](const ImuOutput& o) { out.push_back(o); }));
  auto& log = sim->add(std::make_unique<StepLog>());
  sim->runUntil(sim->trajectory().durationNs());
  ASSERT_EQ(out.size(), static_cast<size_t>(sim->trajectory().durationNs() / 5'000'000) + 1);
  const Eigen::Vector3d g_I(0, 0, -kGravity);
  double max_horizontal_acc = 0, max_rate = 0;
  for (size_t k = 0; k < out.size(); ++k) {
    const BodyTruth& t = log.truth[5 * k];  // 1 kHz physics, 200 Hz IMU
    ASSERT_EQ(t.t_ns, out[k].measured.t_ns);
    const Eigen::Vector3d f = t.q_IB.toRotationMatrix().transpose() * (t.a_I - g_I);
    EXPECT_LT((out[k].measured.acc_B - f).norm(), 1e-12);
    EXPECT_LT((out[k].measured.gyr_B - t.omega_B).norm(), 1e-15);
    // MuJoCo's sensors, computed independently from the spatial accelerations
    EXPECT_LT((out[k].measured.acc_B - log.mj_acc[5 * k]).norm(), 1e-9);
    EXPECT_LT((out[k].measured.gyr_B - log.mj_gyr[5 * k]).norm(), 1e-12);
    max_horizontal_acc = std::max(max_horizontal_acc, t.a_I.head<2>().norm());
    max_rate = std::max(max_rate, t.omega_B.norm());
  }
  // the flight is not trivial
  EXPECT_GT(max_horizontal_acc, 2.0);  // m/s² horizontal
  EXPECT_GT(max_rate, 0.5);
}

TEST(ImuKinematics, AveragedIdealImuIsTheMeanOfTheSubsteps) {
  auto sim = figureEightFlight();
  sensors::ImuParams p;
  p.noise = false;
  std::vector<ImuOutput> out;
  sim->add(std::make_unique<ImuSensor>(p, 1, [&](const ImuOutput& o) { out.push_back(o); }));
  auto& log = sim->add(std::make_unique<StepLog>());
  sim->runUntil(10 * kNsPerSecond);
  ASSERT_EQ(out.size(), 2001u);
  for (size_t k = 1; k < out.size(); ++k) {
    // force over the steps t in [T_k−1, T_k), rate over (T_k−1, T_k]
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    for (size_t j = 5 * (k - 1); j < 5 * k; ++j) f += log.truth[j].f_B / 5;
    for (size_t j = 5 * (k - 1) + 1; j <= 5 * k; ++j) w += log.truth[j].omega_B / 5;
    EXPECT_LT((out[k].measured.acc_B - f).norm(), 1e-12);
    EXPECT_LT((out[k].measured.gyr_B - w).norm(), 1e-14);
  }
  // the force steps chosen are the ones that change the velocity: v(T_k) − v(T_k−1) = Σ a_j dt
  for (size_t k : {1ul, 700ul, 1500ul}) {
    Eigen::Vector3d dv = Eigen::Vector3d::Zero();
    for (size_t j = 5 * (k - 1); j < 5 * k; ++j) dv += log.truth[j].a_I * 1e-3;
    EXPECT_LT((log.truth[5 * k].v_I - log.truth[5 * (k - 1)].v_I - dv).norm(), 1e-12);
  }
}

TEST(ImuKinematics, HoveringIdealImuReadsGravityUp) {
  scenes::SceneSpec spec;
  spec.type = "flat";
  auto world = std::make_shared<const WorldModel>(scenes::generateScene(spec), QuadrotorParams{},
                                                  SensorMounts{});
  WaypointTrajectoryOptions opt;
  opt.yaw_mode = YawMode::kFixed;
  auto traj = std::make_shared<const WaypointTrajectory>(
      std::vector<Eigen::Vector3d>{Eigen::Vector3d(0, 0, 1)}, opt);
  Simulation sim(world, traj);
  sensors::ImuParams p;
  p.noise = false;
  ImuOutput last;
  sim.add(std::make_unique<ImuSensor>(p, 1, [&](const ImuOutput& o) { last = o; }));
  sim.runUntil(kNsPerSecond);
  EXPECT_LT((last.measured.acc_B - Eigen::Vector3d(0, 0, kGravity)).norm(), 1e-9);
  EXPECT_LT(last.measured.gyr_B.norm(), 1e-12);
}

}  // namespace
}  // namespace rvio::sim
