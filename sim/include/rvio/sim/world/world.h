// The MuJoCo world: one MJCF assembled from a scene (scenes::SceneXml) and the quadrotor, loaded
// through MuJoCo 2.2.2's virtual file system. WorldModel is immutable after construction (Model);
// a simulation owns the mutable mjData (Data).
//
// Names other parts rely on:
//   body "quad" (free joint "quad_free"), site "imu" (= frame B), camera "cam0" (MuJoCo camera:
//   looks along its −z, y up; i.e. q_B,cam0 = q_BC · Rx(π)), site "radar0" (= frame R),
//   actuators "thrust0".."thrust3". Quadrotor geoms are in group 3; scene geoms in groups 0..2
//   carry their radar reflectivity in geom_user[gid * nuser_geom + 0] (nuser_geom = 1).
#pragma once

#include <array>
#include <string>

#include "rvio/scenes/scene.h"
#include "rvio/sim/world/mujoco_ptr.h"
#include "rvio/sim/world/quadrotor.h"

namespace rvio::sim {

struct WorldOptions {
  TimeNs step_ns = 1'000'000;  ///< physics step (1 kHz)
  double znear_m = 0.05;       ///< camera clip planes, metres (MuJoCo scales them by extent)
  double zfar_m = 200.0;
};

class WorldModel {
 public:
  /// Assembles and compiles the model; throws MujocoError with MuJoCo's message on failure.
  WorldModel(const scenes::SceneXml& scene, const QuadrotorParams& quad, const SensorMounts& mounts,
             const WorldOptions& options = {});

  const mjModel* model() const { return model_.get(); }
  const std::string& xml() const { return xml_; }  ///< the assembled MJCF (for debugging)
  const QuadrotorParams& quadrotor() const { return quad_; }
  const SensorMounts& mounts() const { return mounts_; }
  TimeNs stepNs() const { return step_ns_; }

  int quadBodyId() const { return quad_body_; }
  int imuSiteId() const { return imu_site_; }
  int cam0Id() const { return cam0_; }
  int radar0SiteId() const { return radar0_site_; }
  const std::array<int, 4>& thrustActuatorIds() const { return thrust_; }
  int quadQposAdr() const { return qpos_adr_; }  ///< p_IB_I (3), q_IB w x y z (4)
  int quadDofAdr() const { return dof_adr_; }    ///< v_I (3, world), ω_B (3, body)

 private:
  std::string xml_;
  MjModelPtr model_;
  QuadrotorParams quad_;
  SensorMounts mounts_;
  TimeNs step_ns_;
  int quad_body_ = -1, imu_site_ = -1, cam0_ = -1, radar0_site_ = -1;
  int qpos_adr_ = 0, dof_adr_ = 0;
  std::array<int, 4> thrust_{-1, -1, -1, -1};
};

/// The MJCF text of the world (what WorldModel compiles).
std::string assembleWorldXml(const scenes::SceneXml& scene, const QuadrotorParams& quad,
                             const SensorMounts& mounts, const WorldOptions& options);

/// Compiles MJCF text through the VFS; throws MujocoError with the parser's message.
MjModelPtr loadModelFromString(const std::string& xml, const std::string& name = "world.xml");

/// Writes the scene's procedural texels (SceneXml::textures) over the compiled model's textures of
/// the same names; call before any renderer context uploads them. Throws MujocoError for a
/// texture the model lacks or whose size differs.
void applySceneTextures(const scenes::SceneXml& scene, mjModel* model);

}  // namespace rvio::sim
