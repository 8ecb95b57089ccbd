// SE(3) geometric tracking controller (T. Lee, M. Leok, N. H. McClamroch, "Geometric tracking
// control of a quadrotor UAV on SE(3)", CDC 2010), on ground truth.
//
//   e_p = p − p_d,  e_v = v − v_d
//   F_I = −K_p e_p − K_v e_v + m (a_d + g e_3)            desired force, g_I = −g e_3
//   b3_d = F_I/|F_I|,  b2_d = b3_d × b1_c / |b3_d × b1_c|, b1_c = (cos ψ_d, sin ψ_d, 0),
//   R_d = [b2_d × b3_d, b2_d, b3_d],  f = F_I · R e_3
//   e_R = ½ (R_dᵀR − RᵀR_d)^∨,  e_ω = ω − RᵀR_d ω_d
//   M = −K_R e_R − K_ω e_ω + ω × Jω − J (ω̂ RᵀR_d ω_d − RᵀR_d ω̇_d)
// ω_d comes from the jerk (differential flatness): h = (j_d − (b3_d·j_d) b3_d)/|F_I/m|,
// ω_d = (−h·b2_d, h·b1_d, ψ̇_d b3_d·e_3) in the frame R_d; ω̇_d is taken as 0.
// Gains are set by natural frequency and damping per loop: K_p = m ω_p², K_v = 2 ζ m ω_p,
// K_R = J ω_R², K_ω = 2 ζ J ω_R.
#pragma once

#include <Eigen/Core>

#include "rvio/sim/world/quadrotor.h"
#include "rvio/sim/world/trajectory.h"
#include "rvio/sim/world/truth.h"

namespace rvio::sim {

struct ControllerGains {
  double position_natural_frequency = 4.0;   ///< ω_p, rad/s
  double attitude_natural_frequency = 25.0;  ///< ω_R, rad/s
  double damping_ratio = 0.9;                ///< ζ
};

struct ControlOutput {
  Eigen::Vector4d thrusts_n = Eigen::Vector4d::Zero();
  double collective_n = 0.0;
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();
  bool saturated = false;
};

class GeometricController {
 public:
  GeometricController(const QuadrotorParams& params, const ControllerGains& gains);
  ControlOutput compute(const BodyTruth& state, const TrajectoryPoint& desired) const;

 private:
  QuadrotorParams params_;
  RotorMixer mixer_;
  Eigen::Vector3d k_p_, k_v_, k_R_, k_w_;
};

}  // namespace rvio::sim
