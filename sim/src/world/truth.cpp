#include "rvio/sim/world/truth.h"

#include "rvio/core/conventions.h"
#include "rvio/sim/world/world.h"

namespace rvio::sim {

BodyTruth readBodyTruth(const WorldModel& world, const mjData* d, TimeNs t_ns) {
  // free joint: qpos = (p_IB_I, q_IB wxyz); qvel = (v_I in world, ω_B in body); qacc likewise
  const mjtNum* qpos = d->qpos + world.quadQposAdr();
  const mjtNum* qvel = d->qvel + world.quadDofAdr();
  const mjtNum* qacc = d->qacc + world.quadDofAdr();
  BodyTruth t;
  t.t_ns = t_ns;
  t.p_IB_I = Eigen::Vector3d(qpos[0], qpos[1], qpos[2]);
  t.q_IB = Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]).normalized();
  t.v_I = Eigen::Vector3d(qvel[0], qvel[1], qvel[2]);
  t.omega_B = Eigen::Vector3d(qvel[3], qvel[4], qvel[5]);
  t.a_I = Eigen::Vector3d(qacc[0], qacc[1], qacc[2]);
  t.alpha_B = Eigen::Vector3d(qacc[3], qacc[4], qacc[5]);
  const Eigen::Matrix3d R_IB = t.q_IB.toRotationMatrix();
  t.v_B = R_IB.transpose() * t.v_I;
  const Eigen::Vector3d g_I(0.0, 0.0, -kGravity);
  t.f_B = R_IB.transpose() * (t.a_I - g_I);
  return t;
}

}  // namespace rvio::sim
