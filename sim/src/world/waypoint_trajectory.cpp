#include <cmath>
#include <stdexcept>

#include "rvio/sim/world/trajectory.h"

namespace rvio::sim {

namespace {
constexpr double kHeadingMinSpeed = 0.5;  // m/s: below it the heading is held
constexpr double kHeadingSampleS = 0.25;
}  // namespace

WaypointTrajectory::WaypointTrajectory(const std::vector<Eigen::Vector3d>& waypoints,
                                       const WaypointTrajectoryOptions& options)
    : hold_s_(options.hold_s), fixed_yaw_(options.yaw_rad) {
  if (waypoints.empty()) throw std::invalid_argument("trajectory: at least one waypoint needed");
  if (!(options.max_speed_mps > 0)) throw std::invalid_argument("trajectory: speed must be > 0");
  if (!(options.hold_s >= 0)) throw std::invalid_argument("trajectory: hold must be >= 0");
  const int n = static_cast<int>(waypoints.size());
  Eigen::MatrixXd values(n, 3);
  for (int i = 0; i < n; ++i) values.row(i) = waypoints[i].transpose();
  // segment times proportional to length at 1 m/s (the first and last, which start or end at
  // rest, at half that speed), then one exact rescale to the speed asked
  std::vector<double> times{0.0};
  for (int i = 1; i < n; ++i) {
    const double d = (waypoints[i] - waypoints[i - 1]).norm();
    if (d < 1e-6) {
      throw std::invalid_argument("trajectory: waypoints " + std::to_string(i - 1) + " and " +
                                  std::to_string(i) + " coincide");
    }
    const bool end_segment = (i == 1 || i == n - 1) && n > 2;
    times.push_back(times.back() + (end_segment ? 2.0 * d : d));
  }
  double vmax = 0;
  if (n > 1) {
    const QuinticSpline unit(times, values);
    const int samples = 64 * (n - 1);
    for (int k = 0; k <= samples; ++k) {
      vmax = std::max(vmax, unit.eval(times.back() * k / samples, 1).norm());
    }
    const double scale = vmax / options.max_speed_mps;
    for (double& t : times) t = hold_s_ + t * scale;
    max_speed_ = options.max_speed_mps;
  } else {
    times[0] = hold_s_;
  }
  position_ = std::make_unique<QuinticSpline>(times, values);
  duration_ns_ = secondsToNs(times.back());

  if (options.yaw_mode == YawMode::kVelocity && n > 1) {
    // heading samples, held while slow, back-filled before the first valid one, unwrapped
    const double end = times.back();
    const int count = static_cast<int>(std::ceil(end / kHeadingSampleS)) + 1;
    std::vector<double> ts, yaw;
    double last = std::nan("");
    for (int k = 0; k < count; ++k) {
      const double t = std::min(end, k * kHeadingSampleS);
      if (!ts.empty() && t <= ts.back()) break;
      const Eigen::Vector3d v = position_->eval(t, 1);
      if (std::hypot(v.x(), v.y()) > kHeadingMinSpeed) last = std::atan2(v.y(), v.x());
      ts.push_back(t);
      yaw.push_back(last);
    }
    double first = options.yaw_rad;
    for (double y : yaw) {
      if (!std::isnan(y)) {
        first = y;
        break;
      }
    }
    for (double& y : yaw) {
      if (!std::isnan(y)) break;
      y = first;
    }
    for (size_t k = 1; k < yaw.size(); ++k) {
      if (std::isnan(yaw[k])) yaw[k] = yaw[k - 1];
      yaw[k] = yaw[k - 1] + std::remainder(yaw[k] - yaw[k - 1], 2 * M_PI);
    }
    Eigen::MatrixXd yv(static_cast<int>(yaw.size()), 1);
    for (size_t k = 0; k < yaw.size(); ++k) yv(static_cast<int>(k), 0) = yaw[k];
    yaw_ = std::make_unique<QuinticSpline>(ts, yv);
  }
}

TrajectoryPoint WaypointTrajectory::at(TimeNs t_ns) const {
  const double t = nsToSeconds(t_ns);
  TrajectoryPoint p;
  p.p_I = position_->eval(t, 0);
  p.v_I = position_->eval(t, 1);
  p.a_I = position_->eval(t, 2);
  p.j_I = position_->eval(t, 3);
  p.s_I = position_->eval(t, 4);
  if (yaw_) {
    p.yaw = yaw_->eval(t, 0)[0];
    p.yaw_rate = yaw_->eval(t, 1)[0];
    p.yaw_acc = yaw_->eval(t, 2)[0];
  } else {
    p.yaw = fixed_yaw_;
  }
  return p;
}

std::vector<Eigen::Vector3d> figureEightWaypoints(const Eigen::Vector3d& center, double size_x,
                                                  double size_y, double dz, int laps,
                                                  int points_per_lap) {
  std::vector<Eigen::Vector3d> out;
  const int total = laps * points_per_lap;
  for (int j = 0; j <= total; ++j) {
    const double phi = 2 * M_PI * j / points_per_lap;
    out.push_back(center + Eigen::Vector3d(0.5 * size_x * std::sin(phi),
                                           0.5 * size_y * std::sin(2 * phi),
                                           0.5 * dz * std::sin(2 * phi)));
  }
  return out;
}

}  // namespace rvio::sim
