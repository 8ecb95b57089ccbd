// A tiny software renderer and a known smooth trajectory for the estimator's scene tests: two
// textured planes (a wall and a floor) ray-cast per pixel, and the exact IMU readings of the
// trajectory. Everything is deterministic (hashed value-noise texture).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>

#include "rvio/core/conventions.h"
#include "rvio/estimator/math/so3.h"
#include "rvio/core/messages.h"

namespace rvio::test {

/// Smooth value noise in [0, 1] on a plane, `cell` metres per lattice step.
inline double valueNoise(double u, double v, double cell, uint32_t seed) {
  auto hash = [seed](int64_t i, int64_t j) {
    uint64_t h = static_cast<uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                 (static_cast<uint64_t>(j) + seed) * 0xC2B2AE3D27D4EB4Full;
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    return static_cast<double>(h & 0xFFFFFF) / static_cast<double>(0xFFFFFF);
  };
  const double x = u / cell, y = v / cell;
  const double fx = std::floor(x), fy = std::floor(y);
  const int64_t i = static_cast<int64_t>(fx), j = static_cast<int64_t>(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const double a = hash(i, j), b = hash(i + 1, j), c = hash(i, j + 1), d = hash(i + 1, j + 1);
  return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
}

/// A wall x = wall_x (facing −x) and a floor z = floor_z, both textured.
struct PlaneScene {
  double wall_x = 5.0;
  double floor_z = -1.5;
  double coarse_cell = 0.25;  ///< m
  double fine_cell = 0.07;    ///< m
  double fine_weight = 0.45;  ///< 0: only the coarse, smooth octave

  double intensity(double u, double v) const {
    const double fine = fine_weight > 0.0 ? valueNoise(u, v, fine_cell, 2) : 0.0;
    return 255.0 * ((1.0 - fine_weight) * valueNoise(u, v, coarse_cell, 1) + fine_weight * fine);
  }

  /// Renders the view of a camera with pose (q_IC, p_IC_I).
  cv::Mat render(const PinholeIntrinsics& k, const Eigen::Quaterniond& q_IC,
                 const Eigen::Vector3d& p_IC) const {
    cv::Mat img(k.height, k.width, CV_8UC1);
    const Eigen::Matrix3d r = q_IC.toRotationMatrix();
    for (int y = 0; y < k.height; ++y) {
      auto* row = img.ptr<uint8_t>(y);
      for (int x = 0; x < k.width; ++x) {
        const Eigen::Vector3d d = r * Eigen::Vector3d((x - k.cx) / k.fx, (y - k.cy) / k.fy, 1.0);
        double best = 1e9, value = 128.0;
        if (d.x() > 1e-9) {
          const double t = (wall_x - p_IC.x()) / d.x();
          if (t > 0 && t < best) {
            best = t;
            const Eigen::Vector3d p = p_IC + t * d;
            value = intensity(p.y(), p.z());
          }
        }
        if (d.z() < -1e-9) {
          const double t = (floor_z - p_IC.z()) / d.z();
          if (t > 0 && t < best) {
            best = t;
            const Eigen::Vector3d p = p_IC + t * d;
            value = intensity(p.x() + 100.0, p.y());
          }
        }
        row[x] = static_cast<uint8_t>(std::clamp(value, 0.0, 255.0));
      }
    }
    return img;
  }
};

/// Body pose and derivatives at time t.
struct TrajectoryPoint {
  Eigen::Quaterniond q_IB;
  Eigen::Vector3d p_IB_I, v_I, a_I, omega_B;
};

/// Still for `still_s`, then p = A ⊙ (1 − cos(w τ)), θ = B ⊙ (1 − cos(w_θ τ)), q_IB = Exp(θ).
struct WobbleTrajectory {
  double still_s = 0.5;
  Eigen::Vector3d A{0.6, 0.5, 0.3}, w{0.9, 1.3, 1.1};
  Eigen::Vector3d B{0.08, 0.06, 0.12}, wt{1.2, 0.9, 1.0};

  TrajectoryPoint at(double t) const {
    const double tau = std::max(0.0, t - still_s);
    TrajectoryPoint s;
    const Eigen::Vector3d c = (w * tau).array().cos(), sn = (w * tau).array().sin();
    s.p_IB_I = A.cwiseProduct(Eigen::Vector3d::Ones() - c);
    s.v_I = A.cwiseProduct(w).cwiseProduct(sn);
    s.a_I = t > still_s ? Eigen::Vector3d(A.cwiseProduct(w).cwiseProduct(w).cwiseProduct(c))
                        : Eigen::Vector3d::Zero();
    const Eigen::Vector3d ct = (wt * tau).array().cos(), st = (wt * tau).array().sin();
    const Eigen::Vector3d theta = B.cwiseProduct(Eigen::Vector3d::Ones() - ct);
    const Eigen::Vector3d theta_dot = B.cwiseProduct(wt).cwiseProduct(st);
    s.q_IB = estimator::expQuat(theta);
    s.omega_B = estimator::rightJacobian(theta) * theta_dot;
    return s;
  }

  ImuSample imu(TimeNs t_ns) const {
    const TrajectoryPoint s = at(nsToSeconds(t_ns));
    ImuSample m;
    m.t_ns = t_ns;
    m.acc_B = s.q_IB.conjugate() * (s.a_I - Eigen::Vector3d(0, 0, -kGravity));
    m.gyr_B = s.omega_B;
    return m;
  }
};

/// Camera looking along the body x axis (C: z forward, x right, y down; B: x fwd, y left, z up).
inline SensorExtrinsics forwardCamera() {
  SensorExtrinsics e;
  Eigen::Matrix3d r_bc;
  r_bc << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  e.q_BS = Eigen::Quaterniond(r_bc);
  e.p_BS_B = Eigen::Vector3d(0.1, 0.0, 0.0);
  return e;
}

}  // namespace rvio::test
