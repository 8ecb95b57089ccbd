// The IMU model: ideal readings from the world, averaged over the physics sub-steps of each
// output period, plus Kalibr's discrete noise model generated at the output rate Δt = 1/rate:
//
//   a_meas[k] = f_B[k] + b_a[k] + σ_a/√Δt · w_a[k]       b_a[0] ~ N(0, σ_a0² I)
//   ω_meas[k] = ω_B[k] + b_g[k] + σ_g/√Δt · w_g[k]       b_g[0] ~ N(0, σ_g0² I)
//   b[k] = b[k−1] + σ_b·√Δt · w_b[k]                      w ~ N(0, I), independent
//
// Every w is the draw of a counter-based stream keyed by (seed, "<name>.<signal>", k), so a
// sample's noise depends only on the seed, the sensor name and k.
#pragma once

#include <Eigen/Core>

#include "rvio/core/messages.h"
#include "rvio/sensors/imu/imu_params.h"
#include "rvio/core/random.h"

namespace rvio::sensors {

/// Noise-free readings of one period.
struct ImuReading {
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();      ///< specific force, m/s²
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();  ///< angular rate, rad/s
};

/// Means over one IMU period (T_{k−1}, T_k] from physics sub-steps. Each sub-step t passes the
/// specific force that holds on [t, t+dt) and the angular rate that holds on (t−dt, t] (the
/// semi-implicit Euler step: a(t) changes the velocity, then ω(t+dt) turns the body). So the
/// period's mean force uses the steps t ∈ [T_{k−1}, T_k) and its mean rate t ∈ (T_{k−1}, T_k]:
/// Σ f dt is exactly the velocity change in a fixed frame, Σ ω dt the rotation about a fixed axis.
class ImuSubstepAverager {
 public:
  void add(const Eigen::Vector3d& f_B, const Eigen::Vector3d& omega_B);
  /// The means of the period ending at the last add(); starts the next period. The first period
  /// (nothing before t = 0) gives the instantaneous values.
  ImuReading take();

 private:
  Eigen::Vector3d f_sum_ = Eigen::Vector3d::Zero(), w_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_pending_ = Eigen::Vector3d::Zero(), w_last_ = Eigen::Vector3d::Zero();
  int n_f_ = 0, n_w_ = 0;
  bool has_pending_ = false;
};

/// Kalibr's discrete noise and bias random walk at the output rate.
class ImuNoiseModel {
 public:
  ImuNoiseModel(const ImuParams& params, uint64_t seed);
  /// Sample k (k = 0, 1, 2, ... in order: the biases walk one step per call after the first).
  ImuSample apply(TimeNs t_ns, uint64_t k, const ImuReading& ideal);
  const Eigen::Vector3d& accelerometerBias() const { return b_a_; }
  const Eigen::Vector3d& gyroscopeBias() const { return b_g_; }

 private:
  ImuParams params_;
  double sqrt_dt_;
  RandomStream acc_white_, gyr_white_, acc_walk_, gyr_walk_, turn_on_;
  Eigen::Vector3d b_a_ = Eigen::Vector3d::Zero(), b_g_ = Eigen::Vector3d::Zero();
  uint64_t next_k_ = 0;
};

}  // namespace rvio::sensors
