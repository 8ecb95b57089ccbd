// Reference trajectories for the quadrotor: position with its first four derivatives and yaw.
//
// QuinticSpline interpolates knots (t_i, x_i) with one quintic polynomial per segment, C⁴ at the
// interior knots (position to snap continuous) and at rest at both ends (velocity = acceleration
// = 0). Its coefficients solve one linear system of 6·M equations for M segments: 2 interpolation
// conditions per segment, continuity of derivatives 1..4 at each interior knot, and the 4 end
// conditions. Scaling all segment durations by k scales the k-th derivative by k^(−n), so the
// speed scale is exact.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "rvio/core/time.h"

namespace rvio::sim {

/// The desired state of the flat outputs (position, yaw) at one time.
struct TrajectoryPoint {
  Eigen::Vector3d p_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d j_I = Eigen::Vector3d::Zero();  ///< jerk
  Eigen::Vector3d s_I = Eigen::Vector3d::Zero();  ///< snap
  double yaw = 0.0, yaw_rate = 0.0, yaw_acc = 0.0;
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// Desired state at t; before 0 and after duration() it holds the end points at rest.
  virtual TrajectoryPoint at(TimeNs t_ns) const = 0;
  virtual TimeNs durationNs() const = 0;
};

/// A C⁴ quintic interpolating spline of vectors of dimension D (D = columns of `values`).
class QuinticSpline {
 public:
  /// `times` strictly increasing (seconds), `values` one row per knot. One knot: a constant.
  QuinticSpline(std::vector<double> times, const Eigen::MatrixXd& values);
  /// Derivative `order` (0..5) at time t (seconds), clamped to [t_0, t_N].
  Eigen::VectorXd eval(double t, int order = 0) const;
  double startTime() const { return times_.front(); }
  double endTime() const { return times_.back(); }

 private:
  std::vector<double> times_;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> coeffs_;  ///< per segment, in local τ
  Eigen::VectorXd constant_;
};

/// How the yaw reference is made.
enum class YawMode {
  kFixed,     ///< constant yaw
  kVelocity,  ///< yaw along the horizontal velocity (held while slower than 0.5 m/s)
};

struct WaypointTrajectoryOptions {
  double max_speed_mps = 2.0;  ///< the path is timed so its largest speed is exactly this
  double hold_s = 2.0;         ///< hover at the first waypoint before moving
  YawMode yaw_mode = YawMode::kVelocity;
  double yaw_rad = 0.0;  ///< kFixed: the yaw; kVelocity: the yaw before moving
};

/// Through waypoints with segment times proportional to their lengths, scaled to max_speed_mps;
/// yaw from a second quintic spline through heading samples every 0.25 s.
class WaypointTrajectory : public Trajectory {
 public:
  /// Throws std::invalid_argument for fewer than 1 waypoint, repeated consecutive points or a
  /// non-positive speed.
  WaypointTrajectory(const std::vector<Eigen::Vector3d>& waypoints,
                     const WaypointTrajectoryOptions& options);
  TrajectoryPoint at(TimeNs t_ns) const override;
  TimeNs durationNs() const override { return duration_ns_; }
  /// The largest speed of the path (equals max_speed_mps up to the sampling used to scale it).
  double maxSpeed() const { return max_speed_; }

 private:
  double hold_s_;
  std::unique_ptr<QuinticSpline> position_;
  std::unique_ptr<QuinticSpline> yaw_;  ///< null: fixed yaw
  double fixed_yaw_;
  TimeNs duration_ns_ = 0;
  double max_speed_ = 0;
};

/// Waypoints of a figure-eight (a lemniscate of Gerono) centred at `center`: `laps` laps of
/// `points_per_lap` points, x ∈ ±size_x/2, y ∈ ±size_y/2, z varying by ±dz/2 (twice per lap);
/// starts and ends at the centre.
std::vector<Eigen::Vector3d> figureEightWaypoints(const Eigen::Vector3d& center, double size_x,
                                                  double size_y, double dz, int laps,
                                                  int points_per_lap = 16);

}  // namespace rvio::sim
