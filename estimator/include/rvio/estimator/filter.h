// The filter core: state, IMU propagation ("IMU averaging") and the generic update. The
// Odometry (odometry.h) adds buffering, time ordering, the image and radar updates and health.
//
// Propagation over [t_state, t]: the mean is integrated step by step between IMU samples
// (each step uses the interpolated reading at its midpoint); the covariance is propagated ONCE
// for the whole interval, with F and G of a single step of length t − t_state evaluated at the
// state at t_state and the time-weighted mean IMU reading (ROVIO's merged prediction).
// Docs: docs/estimator.md ("The filter").
#pragma once

#include "rvio/estimator/propagation/imu_buffer.h"
#include "rvio/estimator/propagation/process_noise.h"
#include "rvio/estimator/update/iekf_update.h"

namespace rvio::estimator {

/// Initial standard deviations² of the error state (ROVIO/RadVIO init covariances).
struct InitialCovariance {
  double pos = 1e-4;       ///< m²
  double vel = 1.0;        ///< (m/s)²
  double att = 0.1;        ///< rad², roll/pitch (tilt) from gravity
  /// rad², heading. 0: the first IMU sample DEFINES the world's yaw (gauge), so it is known. A
  /// large heading variance (ROVIO's isotropic 0.1) is not harmless with a body-side attitude
  /// error: every tilt correction δθ* rotates the heading direction of the error state by ½δθ*
  /// (reset Jacobian), which leaks heading variance into tilt; the tilt-heading correlation then
  /// lets vision "correct" the unobservable heading (docs/results/2026-12-15-heading-gauge.md).
  double yaw = 0.0;
  double acc_bias = 1e-3;  ///< (m/s²)²
  double gyr_bias = 5e-7;  ///< (rad/s)²
  double cam_pos = 1e-4;   ///< m², only if camera extrinsics are estimated
  double cam_att = 1e-2;   ///< rad²
  double radar_pos = 1e-4; ///< m²
  double radar_att = 1e-2; ///< rad²
};

struct FilterConfig {
  int max_features = 25;
  bool estimate_camera_extrinsics = false;  ///< off as in the paper: the block stays at P = 0
  bool radar_block = false;                 ///< appends δp_BR_B, δθ_BR to the state
  SensorExtrinsics camera;                  ///< q_BC, p_BC_B (initial value)
  SensorExtrinsics radar;                   ///< q_BR, p_BR_B (initial value)
  ProcessNoise noise;
  InitialCovariance init;
};

/// The initial attitude error covariance (body-side δθ) at q_IB: c.att on the tilt directions,
/// c.yaw about the world vertical.
Mat3 initialAttitudeCovariance(const Quat& q_IB, const InitialCovariance& c);

class Filter {
 public:
  explicit Filter(const FilterConfig& config);

  /// Gravity alignment: q_IB is the least rotation taking f/|f| to +z (yaw 0), p = 0, v = 0.
  /// Attitude covariance: init.att on the tilt, init.yaw about the world vertical (R_IBᵀ e_z).
  void initialize(TimeNs t_ns, const Vec3& acc_B);
  bool initialized() const { return initialized_; }

  /// Propagates the state to t_ns; `imu` must cover [state().t_ns, t_ns]. False otherwise.
  bool propagateTo(const ImuBuffer& imu, TimeNs t_ns);

  /// One (iterated) update; see iekf_update.h.
  UpdateResult update(const MatX& R, const MeasurementFunction& h, const IekfOptions& options) {
    return iekfUpdate(state_, R, h, options);
  }

  FilterState& state() { return state_; }
  const FilterState& state() const { return state_; }
  const FilterConfig& config() const { return config_; }

 private:
  FilterConfig config_;
  FilterState state_;
  bool initialized_ = false;
  MatX f_, g_;  // scratch, reused between intervals
};

}  // namespace rvio::estimator
