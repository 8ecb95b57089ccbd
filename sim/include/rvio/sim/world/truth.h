// Ground truth of the body at one physics step, and the snapshot of the world sensors see.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rvio/core/time.h"

namespace rvio::sim {

class WorldModel;

/// Kinematic truth of B at time t_ns, all from one consistent mjData state.
///
/// Time semantics (MuJoCo's semi-implicit Euler, which the clock uses): the step from t to t+dt
/// applies a_I(t) to the velocity, then moves with the NEW velocity: v(t+dt) = v(t) + a_I(t)·dt,
/// p(t+dt) = p(t) + v(t+dt)·dt, q(t+dt) = q(t) ⊗ Exp(ω_B(t+dt)·dt). So a_I and f_B hold on
/// [t, t+dt) and ω_B(t) on (t−dt, t].
struct BodyTruth {
  TimeNs t_ns = 0;
  Eigen::Vector3d p_IB_I = Eigen::Vector3d::Zero();         ///< position of B in I, m
  Eigen::Quaterniond q_IB = Eigen::Quaterniond::Identity();  ///< attitude, B -> I
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();             ///< velocity of B in I, m/s
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();             ///< the same, in B: R_IB^T v_I
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();         ///< angular rate of B w.r.t. I, in B
  Eigen::Vector3d a_I = Eigen::Vector3d::Zero();             ///< acceleration of B in I, m/s²
  Eigen::Vector3d alpha_B = Eigen::Vector3d::Zero();         ///< angular acceleration, in B
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();  ///< specific force R_IB^T (a_I − g_I), m/s²
};

/// What a sensor sees at one physics step. `data` is fully forwarded for time `truth.t_ns`
/// (positions, velocities: xpos, xmat, cam_xpos, site_xpos, cvel, ...; accelerations: qacc,
/// actuator forces), so a renderer may call mjv_updateScene(model, data, ...) and a ray caster
/// mj_ray(model, data, ...) / mj_objectVelocity(...) on it directly.
/// Contract: sensors never modify `data` (it is non-const only because mjv_updateScene takes
/// mjData*); a sensor that needs another state (motion blur, mid-chirp) uses its own mjData copy.
struct WorldSnapshot {
  BodyTruth truth;
  const WorldModel* world = nullptr;
  const mjModel* model = nullptr;
  mjData* data = nullptr;
  uint64_t step_index = 0;  ///< physics steps since t = 0
};

/// Reads the truth of the quadrotor body from a forwarded mjData.
BodyTruth readBodyTruth(const WorldModel& world, const mjData* data, TimeNs t_ns);

}  // namespace rvio::sim
