// The top level of a scenario file; the sections have their own readers (scenario_sections.h,
// sensor_settings.h).
#include <cmath>
#include <filesystem>

#include "rvio/eval/run_folder.h"
#include "scenario_sections.h"

namespace rvio::sim {

namespace {

// Rates of periodic outputs must land on physics steps.
void checkDivides(config::MapReader& r, const std::string& key, double rate_hz, int physics_hz,
                  const std::string& what) {
  const double ratio = physics_hz / rate_hz;
  if (rate_hz > 0 && std::abs(ratio - std::round(ratio)) > 1e-9) {
    r.fail(key, "must divide physics_rate_hz (" + std::to_string(physics_hz) + ") evenly: " + what);
  }
}

Scenario readScenario(const YAML::Node& root, config::Diagnostics& diag, const std::string& base) {
  Scenario s;
  if (!root.IsDefined() || root.IsNull()) return s;  // the load already reported it
  config::MapReader r(root, "", diag);
  if (r.required("name", s.name)) {
    // the run folder's name (DIR/<name>/): never a path, never long enough to hurt
    if (const std::string problem = eval::folderNameProblem(s.name); !problem.empty()) {
      r.fail("name", problem);
    }
  }
  r.optional("seed", s.seed);
  r.optional("duration_s", s.duration_s, config::range(0.001, 86400.0));
  r.optional("physics_rate_hz", s.physics_rate_hz, config::intRange(500, 100000));
  if (s.physics_rate_hz > 0 && kNsPerSecond % s.physics_rate_hz != 0) {
    r.fail("physics_rate_hz", "must give a whole number of nanoseconds per step (e.g. 500, 1000, "
                              "2000)");
  }
  r.optional("groundtruth_rate_hz", s.groundtruth_rate_hz, config::range(1.0, 100000.0));
  checkDivides(r, "groundtruth_rate_hz", s.groundtruth_rate_hz, s.physics_rate_hz,
               "ground truth is sampled on physics steps");

  config::MapReader scene = r.map("scene", true);
  readSceneSettings(scene, s.scene, base);
  config::MapReader trajectory = r.map("trajectory", true);
  readTrajectorySettings(trajectory, s.trajectory);
  config::MapReader quad = r.map("quadrotor");
  readQuadrotorParams(quad, s.quadrotor);
  config::MapReader controller = r.map("controller");
  readControllerGains(controller, s.controller);
  config::MapReader sensors = r.map("sensors");
  readSensorSettings(sensors, s.sensors, s.mounts);
  // an absent `sensors` or `imu` map reports on the key path without a position
  config::MapReader imu = sensors.present() ? sensors.map("imu")
                                            : config::MapReader(YAML::Node(), "sensors.imu", diag);
  checkDivides(imu, "rate_hz", s.sensors.imu.rate_hz, s.physics_rate_hz,
               "the IMU averages whole physics steps");
  if (sensors.present() && s.sensors.camera) {
    config::MapReader camera = sensors.map("camera");
    checkDivides(camera, "rate_hz", s.sensors.camera->rate_hz, s.physics_rate_hz,
                 "frames are rendered on physics steps");
  }
  config::MapReader estimator = r.map("estimator");
  readEstimatorSettings(estimator, s.estimator);
  config::MapReader faults = r.map("faults");
  readFaultSettings(faults, s.faults);
  config::MapReader expected = r.map("expected");
  readExpectedOutcome(expected, s.expected);
  r.finish();
  return s;
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& label, const std::string& base) {
  config::Diagnostics diag(label);
  const YAML::Node root = config::parseYamlString(text, diag);
  Scenario s = readScenario(root, diag, base);
  diag.throwIfAny();
  return s;
}

Scenario loadScenario(const std::string& path) {
  config::Diagnostics diag(path);
  const YAML::Node root = config::loadYamlFile(path, diag);
  const std::string base = std::filesystem::path(path).parent_path().string();
  Scenario s = readScenario(root, diag, base.empty() ? "." : base);
  diag.throwIfAny();
  s.source_file = path;
  return s;
}

std::string scenarioToYaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(15);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  if (s.duration_s > 0) out << YAML::Key << "duration_s" << YAML::Value << s.duration_s;
  out << YAML::Key << "physics_rate_hz" << YAML::Value << s.physics_rate_hz;
  out << YAML::Key << "groundtruth_rate_hz" << YAML::Value << s.groundtruth_rate_hz;
  const auto section = [&out](const char* key, const auto& write_body) {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    write_body();
    out << YAML::EndMap;
  };
  section("scene", [&] { writeSceneSettings(out, s.scene); });
  section("trajectory", [&] { writeTrajectorySettings(out, s.trajectory); });
  section("quadrotor", [&] { writeQuadrotorParams(out, s.quadrotor); });
  section("controller", [&] { writeControllerGains(out, s.controller); });
  section("sensors", [&] { writeSensorSettings(out, s.sensors, s.mounts); });
  section("estimator", [&] { writeEstimatorSettings(out, s.estimator); });
  if (s.faults.any()) section("faults", [&] { writeFaultSettings(out, s.faults); });
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

TimeNs flightDurationNs(const Scenario& s, const Trajectory& trajectory) {
  return s.duration_s > 0 ? secondsToNs(s.duration_s) : trajectory.durationNs() + kNsPerSecond;
}

std::unique_ptr<Simulation> makeSimulation(const Scenario& s) {
  WorldOptions options;
  options.step_ns = s.stepNs();
  auto world = std::make_shared<const WorldModel>(makeScene(s.scene), s.quadrotor, s.mounts, options);
  return std::make_unique<Simulation>(world, makeTrajectory(s.trajectory), s.controller);
}

}  // namespace rvio::sim
