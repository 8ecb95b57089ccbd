// The `trajectory` section and the trajectory it describes.
#include <cmath>

#include "scenario_sections.h"

namespace rvio::sim {

namespace {

// Far beyond any scene (scenes are at most a few hundred metres), near enough that every
// derived time and spline coefficient stays a sane double.
constexpr double kMaxCoordinateM = 10'000.0;
// A spline per segment: enough for any lawn-mower survey, small enough to allocate.
constexpr size_t kMaxWaypoints = 1000;

std::string withinProblem(const Eigen::Vector3d& p) {
  if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxCoordinateM) {
    return "must have finite coordinates within ±10000 m (10 km)";
  }
  return "";
}

}  // namespace

void readTrajectorySettings(config::MapReader& r, TrajectorySettings& t) {
  r.optional("type", t.type, config::oneOf({"waypoints", "figure_eight"}));
  r.optional("speed_mps", t.speed_mps, config::range(0.01, 30.0));
  r.optional("hold_s", t.hold_s, config::range(0.0, 3600.0));
  r.optional("yaw", t.yaw, config::oneOf({"velocity", "fixed"}));
  r.optional("yaw_deg", t.yaw_deg, config::range(-360.0, 360.0));
  const bool has_waypoints = r.has("waypoints");
  const YAML::Node wps = r.raw("waypoints");
  if (has_waypoints) {
    const std::string key = r.path() + ".waypoints";
    if (!wps.IsSequence() || wps.size() == 0) {
      r.diagnostics().add(wps, key, "expected a non-empty list of points [x, y, z]");
    } else if (wps.size() > kMaxWaypoints) {
      r.diagnostics().add(wps, key, "has " + std::to_string(wps.size()) + " points; at most " +
                                        std::to_string(kMaxWaypoints));
    } else {
      t.waypoints.clear();
      for (size_t i = 0; i < wps.size(); ++i) {
        Eigen::Vector3d p;
        if (!config::convertNode(wps[i], p)) {
          r.diagnostics().add(wps[i], key + "[" + std::to_string(i) + "]",
                              "expected a list of 3 numbers [x, y, z]");
        } else if (const std::string far = withinProblem(p); !far.empty()) {
          r.diagnostics().add(wps[i], key + "[" + std::to_string(i) + "]", far);
        } else if (!t.waypoints.empty() && (p - t.waypoints.back()).norm() < 1e-3) {
          r.diagnostics().add(wps[i], key + "[" + std::to_string(i) + "]",
                              "repeats the previous waypoint (they must be >= 1 mm apart)");
        } else {
          t.waypoints.push_back(p);
        }
      }
    }
  }
  if (r.optional("center", t.center)) {
    if (const std::string far = withinProblem(t.center); !far.empty()) r.fail("center", far);
  }
  std::vector<double> size{t.size_m.x(), t.size_m.y()};
  if (r.optional("size_m", size)) {
    if (size.size() != 2 || !(size[0] > 0) || !(size[1] > 0) || !(size[0] <= kMaxCoordinateM) ||
        !(size[1] <= kMaxCoordinateM)) {
      r.fail("size_m", "must be a list of 2 numbers in (0, 10000] m [x, y]");
    } else {
      t.size_m = Eigen::Vector2d(size[0], size[1]);
    }
  }
  r.optional("height_variation_m", t.height_variation_m, config::range(0.0, 100.0));
  r.optional("laps", t.laps, config::intRange(1, 1000));
  if (r.present() && t.type == "waypoints" && !has_waypoints) {
    r.fail("waypoints", "is required for type 'waypoints' (a list of points [x, y, z])");
  }
  if (t.type == "figure_eight" && has_waypoints) {
    r.fail("waypoints", "is not used by type 'figure_eight' (remove it or use type 'waypoints')");
  }
  r.finish();
}

void writeTrajectorySettings(YAML::Emitter& out, const TrajectorySettings& t) {
  auto vec3 = [&](const Eigen::Vector3d& v) {
    out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
  };
  out << YAML::Key << "type" << YAML::Value << t.type;
  out << YAML::Key << "speed_mps" << YAML::Value << t.speed_mps;
  out << YAML::Key << "hold_s" << YAML::Value << t.hold_s;
  out << YAML::Key << "yaw" << YAML::Value << t.yaw;
  out << YAML::Key << "yaw_deg" << YAML::Value << t.yaw_deg;
  if (t.type == "waypoints") {
    out << YAML::Key << "waypoints" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : t.waypoints) vec3(p);
    out << YAML::EndSeq;
  } else {
    out << YAML::Key << "center" << YAML::Value;
    vec3(t.center);
    out << YAML::Key << "size_m" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.size_m.x()
        << t.size_m.y() << YAML::EndSeq;
    out << YAML::Key << "height_variation_m" << YAML::Value << t.height_variation_m;
    out << YAML::Key << "laps" << YAML::Value << t.laps;
  }
}

std::shared_ptr<const Trajectory> makeTrajectory(const TrajectorySettings& t) {
  WaypointTrajectoryOptions opt;
  opt.max_speed_mps = t.speed_mps;
  opt.hold_s = t.hold_s;
  opt.yaw_mode = t.yaw == "fixed" ? YawMode::kFixed : YawMode::kVelocity;
  opt.yaw_rad = t.yaw_deg * M_PI / 180.0;
  const std::vector<Eigen::Vector3d> points =
      t.type == "figure_eight"
          ? figureEightWaypoints(t.center, t.size_m.x(), t.size_m.y(), t.height_variation_m, t.laps)
          : t.waypoints;
  return std::make_shared<const WaypointTrajectory>(points, opt);
}

}  // namespace rvio::sim
