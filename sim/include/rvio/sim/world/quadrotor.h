// The quadrotor: physical parameters, its MJCF body and the rotor mixer.
//
// An X-frame of about 1.3 kg, the class of a 450 mm frame with 10-inch propellers (e.g. a DJI
// F450 with 2212/920 kV motors: ~8 N static thrust per rotor, reaction torque ~0.016 N·m per N).
// Rotor k sits at angle 45° + k·90° on an arm of length L, spins with sign s_k = (+, −, +, −)
// (diagonal pairs alike) and produces thrust T_k ∈ [0, T_max] along body +z plus a yaw reaction
// torque s_k·c_m·T_k. The body wrench is
//
//   f   = Σ T_k                      M_x = Σ  y_k T_k
//   M_z = Σ s_k c_m T_k              M_y = Σ −x_k T_k
//
// The body frame B is the IMU frame: the free joint, the centre of mass and the "imu" site are at
// the body origin, so MuJoCo's free-joint velocities are the IMU's.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "rvio/core/messages.h"

namespace rvio::sim {

struct QuadrotorParams {
  double mass_kg = 1.3;
  Eigen::Vector3d inertia_kgm2{0.0123, 0.0123, 0.0224};  ///< principal moments about B
  double arm_length_m = 0.225;                         ///< centre to rotor axis
  double max_thrust_n = 8.0;                           ///< per rotor
  double yaw_moment_coefficient_m = 0.016;             ///< reaction torque / thrust, c_m
};

/// Where the camera and radar sit on the body; filled from the scenario's sensor sections.
struct SensorMounts {
  SensorExtrinsics cam0;            ///< q_BC, p_BC_B of the camera (C: z forward, y down)
  double cam0_fovy_deg = 73.7398;   ///< vertical field of view (720x540, fx = fy = 360)
  int cam0_width = 720;             ///< offscreen buffer size for the renderer
  int cam0_height = 540;
  SensorExtrinsics radar0;          ///< q_BR, p_BR_B of the radar (R: x boresight)
  SensorMounts();                   ///< forward-looking camera and radar, 10 cm ahead of B
};

/// Rotor geometry in B.
struct Rotor {
  Eigen::Vector3d p_B;
  double spin_sign;  ///< s_k, sign of the yaw reaction torque
};
std::array<Rotor, 4> rotors(const QuadrotorParams& params);

/// Maps a body wrench (f, M_B) to rotor thrusts and back.
class RotorMixer {
 public:
  explicit RotorMixer(const QuadrotorParams& params);
  /// Rotor thrusts for the wrench, each clamped to [0, T_max]; `saturated` tells if any was.
  Eigen::Vector4d thrusts(double collective_n, const Eigen::Vector3d& moment_B,
                          bool* saturated = nullptr) const;
  /// The wrench (f, M_x, M_y, M_z) of given rotor thrusts.
  Eigen::Vector4d wrench(const Eigen::Vector4d& thrusts) const { return allocation_ * thrusts; }

 private:
  Eigen::Matrix4d allocation_;  ///< wrench = A · thrusts
  Eigen::Matrix4d inverse_;
  double max_thrust_;
};

/// The <body name="quad"> element with a free joint, its geoms (group 3), the four rotor sites
/// "rotor0".."rotor3", the "imu" site, the "cam0" camera and the "radar0" site; and the matching
/// <actuator> children (site actuators "thrust0".."thrust3", ctrl = thrust in N).
struct QuadrotorXml {
  std::string body;
  std::string actuators;
  std::string sensors;  ///< MuJoCo accelerometer/gyro at "imu" (for cross-checks only)
};
QuadrotorXml quadrotorXml(const QuadrotorParams& params, const SensorMounts& mounts);

}  // namespace rvio::sim
