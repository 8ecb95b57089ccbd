// The top level of a scenario file; the sections have their own readers (scenario_sections.h,
// sensor_settings.h).
#include <cmath>
#include <cstdio>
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

// The longest flight a scenario may ask for, and the most memory a run of it may need.
constexpr double kMaxFlightS = 86'400.0;
constexpr double kMaxRunMemoryBytes = 16e9;

// The flight's duration before the trajectory is built: duration_s, or the path flown at
// speed_mps plus the holds (the trajectory's own time is a little longer: it accelerates).
double estimatedFlightS(const Scenario& s) {
  if (s.duration_s > 0) return s.duration_s;
  const TrajectorySettings& t = s.trajectory;
  const std::vector<Eigen::Vector3d> points =
      t.type == "figure_eight"
          ? figureEightWaypoints(t.center, t.size_m.x(), t.size_m.y(), t.height_variation_m, t.laps)
          : t.waypoints;
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length / t.speed_mps + 2.0 * t.hold_s + 1.0;
}

// What a run keeps for the whole flight: the ground truth, and per configuration its estimate
// (an output per IMU sample, image and radar scan); plus a few images in flight.
double estimatedRunMemoryBytes(const Scenario& s, double flight_s) {
  constexpr double kConfigurations = 4, kBytesPerState = 160, kBytesPerPose = 120;
  double outputs_hz = s.sensors.imu.rate_hz;
  double image_bytes = 0.0;
  if (s.sensors.camera) {
    outputs_hz += s.sensors.camera->rate_hz;
    image_bytes = 64.0 * s.sensors.camera->width * s.sensors.camera->height;
  }
  if (s.sensors.radar.enabled) outputs_hz += s.sensors.radar.params.rate_hz;
  return flight_s * (s.groundtruth_rate_hz * kBytesPerState +
                     kConfigurations * outputs_hz * kBytesPerPose) +
         image_bytes;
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
  // bounds of the whole, once every value is valid
  const bool has_path = s.trajectory.type == "figure_eight" || !s.trajectory.waypoints.empty();
  if (diag.issues().empty() && has_path) {
    const double flight_s = estimatedFlightS(s);
    const double bytes = estimatedRunMemoryBytes(s, flight_s);
    char figures[160];
    if (!(flight_s <= kMaxFlightS)) {
      std::snprintf(figures, sizeof figures, "%.0f s (%.1f h)", flight_s, flight_s / 3600.0);
      r.fail(s.duration_s > 0 ? "duration_s" : "trajectory",
             std::string("gives a flight of about ") + figures + "; at most 86400 s (24 h): set "
             "duration_s, fewer or closer waypoints, or a higher speed_mps");
    } else if (!(bytes <= kMaxRunMemoryBytes)) {
      std::snprintf(figures, sizeof figures, "%.1f GB for %.0f s of flight", bytes / 1e9,
                    flight_s);
      r.fail("groundtruth_rate_hz",
             std::string("with the sensor rates, a run would need about ") + figures +
             " (ground truth and four estimates kept in memory); at most 16 GB: lower the "
             "rates or fly shorter");
    }
  }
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
