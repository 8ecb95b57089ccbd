#include "rvio/sim/world/quadrotor.h"

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "rvio/sim/world/scene_lighting.h"

namespace rvio::sim {

SensorMounts::SensorMounts() {
  // camera looking along B's x axis: z_C = x_B, x_C = −y_B (right), y_C = −z_B (down)
  Eigen::Matrix3d R_BC;
  R_BC.col(0) = -Eigen::Vector3d::UnitY();
  R_BC.col(1) = -Eigen::Vector3d::UnitZ();
  R_BC.col(2) = Eigen::Vector3d::UnitX();
  cam0.q_BS = Eigen::Quaterniond(R_BC);
  cam0.p_BS_B = Eigen::Vector3d(0.10, 0.0, 0.0);
  // radar looking forward too, just below the camera
  radar0.q_BS = Eigen::Quaterniond::Identity();
  radar0.p_BS_B = Eigen::Vector3d(0.10, 0.0, -0.03);
}

std::array<Rotor, 4> rotors(const QuadrotorParams& params) {
  std::array<Rotor, 4> out;
  for (int k = 0; k < 4; ++k) {
    const double angle = M_PI / 4 + k * M_PI / 2;  // front-left, back-left, back-right, front-right
    out[k].p_B = params.arm_length_m * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    out[k].spin_sign = (k % 2 == 0) ? 1.0 : -1.0;
  }
  return out;
}

RotorMixer::RotorMixer(const QuadrotorParams& params) : max_thrust_(params.max_thrust_n) {
  const auto rs = rotors(params);
  for (int k = 0; k < 4; ++k) {
    allocation_(0, k) = 1.0;
    allocation_(1, k) = rs[k].p_B.y();
    allocation_(2, k) = -rs[k].p_B.x();
    allocation_(3, k) = rs[k].spin_sign * params.yaw_moment_coefficient_m;
  }
  inverse_ = allocation_.inverse();
}

Eigen::Vector4d RotorMixer::thrusts(double collective_n, const Eigen::Vector3d& moment_B,
                                    bool* saturated) const {
  const Eigen::Vector4d wrench(collective_n, moment_B.x(), moment_B.y(), moment_B.z());
  Eigen::Vector4d t = inverse_ * wrench;
  bool clamped = false;
  for (int k = 0; k < 4; ++k) {
    if (t[k] < 0.0 || t[k] > max_thrust_) {
      clamped = true;
      t[k] = std::clamp(t[k], 0.0, max_thrust_);
    }
  }
  if (saturated) *saturated = clamped;
  return t;
}

namespace {
std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(17) << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}
std::string quatWxyz(const Eigen::Quaterniond& q) {
  std::ostringstream s;
  s << std::setprecision(17) << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return s.str();
}
}  // namespace

QuadrotorXml quadrotorXml(const QuadrotorParams& p, const SensorMounts& mounts) {
  std::ostringstream b;
  b << std::setprecision(17);
  b << "<body name=\"quad\" pos=\"0 0 1\">\n"
    << "  <freejoint name=\"quad_free\"/>\n"
    << "  <inertial pos=\"0 0 0\" mass=\"" << p.mass_kg << "\" diaginertia=\""
    << vec(p.inertia_kgm2) << "\"/>\n"
    // one collision geom (the core); arms, motors and propeller discs are visual only
    << "  <geom name=\"quad_core\" type=\"box\" size=\"0.08 0.06 0.03\" group=\"3\" "
       "rgba=\"0.15 0.15 0.18 1\"/>\n";
  const auto rs = rotors(p);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d r = rs[k].p_B;
    b << "  <geom name=\"quad_arm" << k << "\" type=\"capsule\" fromto=\"0 0 0 " << vec(r)
      << "\" size=\"0.012\" group=\"3\" contype=\"0\" conaffinity=\"0\" rgba=\"0.2 0.2 0.2 1\"/>\n"
      << "  <geom name=\"quad_motor" << k << "\" type=\"cylinder\" pos=\""
      << vec(r + Eigen::Vector3d(0, 0, 0.02)) << "\" size=\"0.018 0.02\" group=\"3\" "
      << "contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.6 0.6 1\"/>\n"
      << "  <geom name=\"quad_prop" << k << "\" type=\"cylinder\" pos=\""
      << vec(r + Eigen::Vector3d(0, 0, 0.045)) << "\" size=\"0.127 0.002\" group=\"3\" "
      << "contype=\"0\" conaffinity=\"0\" rgba=\"0.8 0.8 0.8 0.3\"/>\n"
      << "  <site name=\"rotor" << k << "\" pos=\"" << vec(r + Eigen::Vector3d(0, 0, 0.045))
      << "\" size=\"0.01\" group=\"3\"/>\n";
  }
  // MuJoCo cameras look along their −z with y up; frame C looks along +z with y down
  const Eigen::Quaterniond q_B_mjcam =
      mounts.cam0.q_BS * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  b << "  <site name=\"imu\" pos=\"0 0 0\" size=\"0.01\" group=\"3\"/>\n"
    << "  <site name=\"radar0\" pos=\"" << vec(mounts.radar0.p_BS_B) << "\" quat=\""
    << quatWxyz(mounts.radar0.q_BS) << "\" size=\"0.01\" group=\"3\"/>\n"
    << "  <camera name=\"cam0\" pos=\"" << vec(mounts.cam0.p_BS_B) << "\" quat=\""
    << quatWxyz(q_B_mjcam) << "\" fovy=\"" << mounts.cam0_fovy_deg << "\"/>\n";
  // the onboard spotlight at the camera, along its optical axis (off unless a scenario asks)
  const Eigen::Vector3d axis_B = mounts.cam0.q_BS * Eigen::Vector3d::UnitZ();
  b << "  " << onboardLightXml(mounts.cam0.p_BS_B.data(), axis_B.data()) << "\n"
    << "</body>\n";

  std::ostringstream a;
  a << std::setprecision(17);
  for (int k = 0; k < 4; ++k) {
    a << "<general name=\"thrust" << k << "\" site=\"rotor" << k << "\" gear=\"0 0 1 0 0 "
      << rs[k].spin_sign * p.yaw_moment_coefficient_m << "\" ctrllimited=\"true\" ctrlrange=\"0 "
      << p.max_thrust_n << "\"/>\n";
  }
  QuadrotorXml xml;
  xml.body = b.str();
  xml.actuators = a.str();
  xml.sensors =
      "<accelerometer name=\"imu_accelerometer\" site=\"imu\"/>\n"
      "<gyro name=\"imu_gyro\" site=\"imu\"/>\n";
  return xml;
}

}  // namespace rvio::sim
