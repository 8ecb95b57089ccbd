// Scenario files (scenarios/*.yaml): what to fly, where, with which sensors. Loaded through
// rvio::config (every problem of a file reported at once, with line, column, key and what is
// allowed); written back complete as the effective config of a run.
//
//   name: default                  # [A-Za-z0-9_-]+, the run folder's name
//   seed: 1                        # sensor noise (radvio sim --seed overrides)
//   duration_s: 60                 # default: the trajectory's length + 1 s
//   physics_rate_hz: 1000          # >= 500, a whole number of ns per step
//   groundtruth_rate_hz: 200       # must divide physics_rate_hz
//   scene: {type: flat, seed: 0, params: {size_m: 100}}   # or {file: my_scene.xml}
//   trajectory:
//     type: waypoints              # waypoints | figure_eight
//     waypoints: [[0, 0, 1.5], [10, 0, 2], ...]
//     speed_mps: 5                 # the largest speed of the path
//     hold_s: 2                    # hover before moving
//     yaw: velocity                # velocity | fixed
//     yaw_deg: 0
//     center: [0, 0, 2]            # figure_eight: centre, size, height variation, laps
//     size_m: [20, 10]
//     height_variation_m: 1
//     laps: 3
//   quadrotor: {mass_kg: 1.3, ...} # optional, see QuadrotorParams
//   controller: {...}              # optional, see ControllerGains
//   sensors: {imu: {...}}          # see sensor_settings.h
//   estimator: {radar_rotation_prior_error_deg: [0, 80, 0]}   # optional, estimator_settings.h
//   faults: {...}                  # optional sensor faults applied by radvio run, see faults.h
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "rvio/scenes/scene.h"
#include "rvio/sim/world/controller.h"
#include "rvio/sim/stream/estimator_settings.h"
#include "rvio/sim/harness/expected_outcome.h"
#include "rvio/sim/stream/faults.h"
#include "rvio/sim/world/quadrotor.h"
#include "rvio/sim/harness/sensor_settings.h"
#include "rvio/sim/world/simulation.h"

namespace rvio::sim {

struct TrajectorySettings {
  std::string type = "waypoints";
  std::vector<Eigen::Vector3d> waypoints;
  double speed_mps = 2.0;
  double hold_s = 2.0;
  std::string yaw = "velocity";
  double yaw_deg = 0.0;
  Eigen::Vector3d center{0.0, 0.0, 2.0};
  Eigen::Vector2d size_m{20.0, 10.0};
  double height_variation_m = 0.0;
  int laps = 1;
};

struct SceneSettings {
  scenes::SceneSpec spec;  ///< type "" when a file is given
  std::string file;        ///< resolved path of an MJCF scene file, or ""
};

struct Scenario {
  std::string name;
  std::string source_file;  ///< where it was loaded from ("" if from text)
  uint64_t seed = 0;
  double duration_s = 0.0;  ///< 0: the trajectory's length + 1 s
  int physics_rate_hz = 1000;
  double groundtruth_rate_hz = 200.0;
  SceneSettings scene;
  TrajectorySettings trajectory;
  QuadrotorParams quadrotor;
  ControllerGains controller;
  SensorMounts mounts;
  SensorSettings sensors;
  EstimatorSettings estimator;  ///< `estimator:` what the harness changes in the estimators
  FaultSettings faults;      ///< `faults:` (faults.h), applied by radvio run
  ExpectedOutcome expected;  ///< `expected:` (expected_outcome.h)

  TimeNs stepNs() const { return kNsPerSecond / physics_rate_hz; }
};

/// Loads and validates a scenario file; throws config::ConfigError listing every problem.
Scenario loadScenario(const std::string& path);
/// The same from YAML text; `file_label` names the text in messages, `base_dir` resolves
/// relative scene files.
Scenario parseScenario(const std::string& yaml_text, const std::string& file_label,
                       const std::string& base_dir = ".");
/// The complete effective scenario as YAML (loads back to the same scenario).
std::string scenarioToYaml(const Scenario& scenario);

/// The scene fragments of the scenario (generated, or read from its file).
scenes::SceneXml makeScene(const SceneSettings& scene);
/// The reference trajectory of the scenario.
std::shared_ptr<const Trajectory> makeTrajectory(const TrajectorySettings& settings);
/// The flight length: duration_s, or the trajectory's length + 1 s.
TimeNs flightDurationNs(const Scenario& scenario, const Trajectory& trajectory);
/// The world and the simulation of the scenario, without sensors.
std::unique_ptr<Simulation> makeSimulation(const Scenario& scenario);

}  // namespace rvio::sim
