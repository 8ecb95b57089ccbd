// A synthetic radar-inertial world for the radar fusion tests (no simulator): an analytic,
// smoothly starting 3-D trajectory with rolling, pitching and yawing, IMU samples from its exact
// derivatives and radar scans of static random points with Doppler from the radar's full
// rigid-body velocity at mid-chirp. Seeded; noise through rvio::RandomStream.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "rvio/core/messages.h"
#include "rvio/core/random.h"
#include "rvio/core/time.h"

namespace rvio::test {

struct TruthSample {
  Eigen::Vector3d p_IB_I, v_B, omega_B, acc_B;
  Eigen::Quaterniond q_IB;
};

struct SyntheticRadarInertial {
  double tau_s = 1.0;  ///< starts at rest: s(t) = t³ / (t² + τ²); 0: s = t (moving, a(0) = 0)
  double speed_scale = 1.0;
  SensorExtrinsics radar;  ///< true q_BR, p_BR_B
  double imu_rate_hz = 200.0;
  double radar_rate_hz = 10.0;
  TimeNs chirp_ns = 18'400'000;
  double acc_noise = 1.4e-3 * std::sqrt(200.0);  ///< m/s² per sample (VN100 density · √rate)
  double gyr_noise = 5.5e-5 * std::sqrt(200.0);  ///< rad/s per sample
  Eigen::Vector3d acc_bias{0.02, -0.01, 0.015};
  Eigen::Vector3d gyr_bias{5e-4, -3e-4, 4e-4};  ///< within the filter prior σ 7e-4 rad/s
  double doppler_noise = std::sqrt(0.002);
  int max_points = 30;
  double outlier_share = 0.0;  ///< share of points with a random radial speed
  std::vector<Eigen::Vector3d> landmarks_I;
  rvio::RandomStream rng;

  explicit SyntheticRadarInertial(uint64_t seed) : rng(seed, "synthetic_radar_inertial") {
    radar.q_BS = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()));
    radar.p_BS_B = Eigen::Vector3d(0.1, 0.02, -0.05);
    for (uint64_t i = 0; i < 4000; ++i) {
      landmarks_I.emplace_back(60.0 * (rng.uniform(i, 0) - 0.5),
                               60.0 * (rng.uniform(i, 1) - 0.5),
                               -3.0 + 9.0 * rng.uniform(i, 2));
    }
  }

  double warp(double t) const { return tau_s > 0 ? t * t * t / (t * t + tau_s * tau_s) : t; }

  Eigen::Vector3d position(double t) const {
    const double s = speed_scale * warp(t);
    return {6.0 * std::sin(0.3 * s), 4.0 * std::sin(0.6 * s), 1.0 * std::sin(0.4 * s)};
  }
  Eigen::Quaterniond attitude(double t) const {
    const double s = warp(t);
    return Eigen::Quaterniond(
        Eigen::AngleAxisd(0.5 * std::sin(0.25 * s), Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(0.1 * std::sin(0.7 * s), Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(0.15 * std::sin(0.9 * s), Eigen::Vector3d::UnitX()));
  }

  TruthSample truth(double t) const {
    constexpr double h = 1e-3;
    TruthSample x;
    x.p_IB_I = position(t);
    x.q_IB = attitude(t);
    const Eigen::Vector3d v_I = (position(t + h) - position(t - h)) / (2 * h);
    const Eigen::Vector3d a_I = (position(t + h) - 2 * x.p_IB_I + position(t - h)) / (h * h);
    x.v_B = x.q_IB.conjugate() * v_I;
    x.acc_B = x.q_IB.conjugate() * (a_I + Eigen::Vector3d(0, 0, 9.81));
    const Eigen::AngleAxisd d(attitude(t - h).conjugate() * attitude(t + h));
    x.omega_B = d.angle() * d.axis() / (2 * h);
    return x;
  }

  ImuSample imu(uint64_t k) const {
    const double t = static_cast<double>(k) / imu_rate_hz;
    const TruthSample x = truth(t);
    ImuSample s;
    s.t_ns = secondsToNs(t);
    for (int i = 0; i < 3; ++i) {
      s.acc_B(i) = x.acc_B(i) + acc_bias(i) + acc_noise * rng.normal(k, 10 + i);
      s.gyr_B(i) = x.omega_B(i) + gyr_bias(i) + gyr_noise * rng.normal(k, 20 + i);
    }
    return s;
  }

  RadarScan scan(uint64_t k) const {
    RadarScan out;
    out.t_ns = secondsToNs(static_cast<double>(k) / radar_rate_hz);
    out.chirp_duration_ns = chirp_ns;
    const TruthSample x = truth(nsToSeconds(out.midChirpNs()));
    const Eigen::Quaterniond q_IR = x.q_IB * radar.q_BS;
    const Eigen::Vector3d p_IR_I = x.p_IB_I + x.q_IB * radar.p_BS_B;
    const Eigen::Vector3d v_R = radar.q_BS.conjugate() * (x.v_B + x.omega_B.cross(radar.p_BS_B));
    for (size_t i = 0; i < landmarks_I.size() && static_cast<int>(out.points.size()) < max_points;
         ++i) {
      const Eigen::Vector3d p_R = q_IR.conjugate() * (landmarks_I[i] - p_IR_I);
      const double r = p_R.norm();
      if (r < 0.5 || r > 20.0) continue;
      if (std::abs(std::atan2(p_R.y(), p_R.x())) > 1.0) continue;
      if (std::abs(std::atan2(p_R.z(), std::hypot(p_R.x(), p_R.y()))) > 1.0) continue;
      RadarPoint p;
      p.p_R = p_R;
      p.snr_db = 20.0;
      const uint64_t key = 1'000'000 * k + i;
      p.v_r = rng.uniform(key, 30) < outlier_share
                  ? 8.0 * (rng.uniform(key, 31) - 0.5)
                  : -p_R.normalized().dot(v_R) + doppler_noise * rng.normal(key, 32);
      out.points.push_back(p);
    }
    return out;
  }
};

}  // namespace rvio::test
