#include "rvio/sensors/imu/imu_model.h"

#include <cmath>
#include <stdexcept>

namespace rvio::sensors {

void ImuSubstepAverager::add(const Eigen::Vector3d& f_B, const Eigen::Vector3d& omega_B) {
  // the force of the previous sub-step held until now; the rate of this one held up to now
  if (has_pending_) {
    f_sum_ += f_pending_;
    ++n_f_;
  }
  f_pending_ = f_B;
  has_pending_ = true;
  w_sum_ += omega_B;
  w_last_ = omega_B;
  ++n_w_;
}

ImuReading ImuSubstepAverager::take() {
  ImuReading r;
  r.f_B = n_f_ > 0 ? Eigen::Vector3d(f_sum_ / n_f_) : f_pending_;
  r.omega_B = n_w_ > 0 ? Eigen::Vector3d(w_sum_ / n_w_) : w_last_;
  f_sum_.setZero();
  w_sum_.setZero();
  n_f_ = n_w_ = 0;
  return r;
}

namespace {
Eigen::Vector3d normal3(const RandomStream& s, uint64_t k, uint32_t first_sub = 0) {
  return Eigen::Vector3d(s.normal(k, first_sub), s.normal(k, first_sub + 1),
                         s.normal(k, first_sub + 2));
}
}  // namespace

ImuNoiseModel::ImuNoiseModel(const ImuParams& p, uint64_t seed)
    : params_(p),
      sqrt_dt_(std::sqrt(1.0 / p.rate_hz)),
      acc_white_(seed, p.name + ".accelerometer.white"),
      gyr_white_(seed, p.name + ".gyroscope.white"),
      acc_walk_(seed, p.name + ".accelerometer.bias_walk"),
      gyr_walk_(seed, p.name + ".gyroscope.bias_walk"),
      turn_on_(seed, p.name + ".turn_on_bias") {
  if (!(p.rate_hz > 0)) throw std::invalid_argument("IMU rate must be > 0");
  if (p.noise) {
    b_a_ = p.accelerometer_turn_on_bias * normal3(turn_on_, 0, 0);
    b_g_ = p.gyroscope_turn_on_bias * normal3(turn_on_, 0, 3);
  }
}

ImuSample ImuNoiseModel::apply(TimeNs t_ns, uint64_t k, const ImuReading& ideal) {
  if (k != next_k_) throw std::logic_error("ImuNoiseModel::apply: samples must come in order");
  ++next_k_;
  ImuSample s;
  s.t_ns = t_ns;
  s.acc_B = ideal.f_B;
  s.gyr_B = ideal.omega_B;
  if (!params_.noise) return s;
  if (k > 0) {
    b_a_ += params_.accelerometer_random_walk * sqrt_dt_ * normal3(acc_walk_, k);
    b_g_ += params_.gyroscope_random_walk * sqrt_dt_ * normal3(gyr_walk_, k);
  }
  s.acc_B += b_a_ + (params_.accelerometer_noise_density / sqrt_dt_) * normal3(acc_white_, k);
  s.gyr_B += b_g_ + (params_.gyroscope_noise_density / sqrt_dt_) * normal3(gyr_white_, k);
  return s;
}

}  // namespace rvio::sensors
