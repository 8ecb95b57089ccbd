// Conventions of the whole project, written once. Every name in the code follows them.
//
// Quaternions
//   Hamilton quaternions (Eigen::Quaterniond, w + xi + yj + zk, ij = k). q_AB rotates a vector
//   expressed in frame B into frame A:  v_A = q_AB * v_B,  R_AB = q_AB.toRotationMatrix().
//   Files (TUM, CSV) store them scalar-last: qx qy qz qw.
//   Error-state perturbations of an attitude are on the RIGHT (body side) unless a function
//   says otherwise:  q_IB = q_IB_hat ⊗ Exp(δθ_B).  The estimator's headers restate this.
//
// Frames
//   I  inertial / world: z up, gravity g_I = (0, 0, -9.81) m/s².
//   B  body = IMU frame (the quadrotor: x forward, y left, z up).
//   C  camera: z forward (optical axis), x right, y down.
//   R  radar: x boresight, y left, z up.
//   Transforms are named by their frames: R_BC, q_BC (camera -> body), p_BC_B (position of the
//   camera origin relative to the body origin, expressed in B), T_IB (pose of B in I).
//
// Time
//   int64_t nanoseconds (TimeNs) everywhere inside; seconds (double) only at file boundaries.
//
// Units
//   SI everywhere, radians in code. A configuration key in other units says so in its name
//   (fov_deg, snr_db).
//
// Radial speed
//   v_r = -mu^T v_R : mu is the unit bearing of the target in the radar frame and v_R the radar's
//   velocity in R. It is the range rate of a static target: negative when approaching.
#pragma once

namespace rvio {

/// Standard gravity magnitude; g_I = (0, 0, -kGravity).
inline constexpr double kGravity = 9.81;

}  // namespace rvio
