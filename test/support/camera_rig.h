// Test fixture: a scene plus a free camera rig (mocap body "rig" with camera "cam0" and the
// onboard light), loaded through MuJoCo's VFS. The rig's pose is the camera frame C (OpenCV:
// z forward, x right, y down) in the world: setPose(p_IC_I, R_IC).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "rvio/scenes/scene.h"
#include "rvio/sim/world/mujoco_runtime.h"
#include "rvio/sim/world/scene_lighting.h"
#include "rvio/sim/world/world.h"

namespace rvio::test {

class CameraRig {
 public:
  explicit CameraRig(const scenes::SceneXml& scene, const std::string& extra_world = "") {
    sim::installMujocoHandlers();
    const double light_pos[3] = {0, 0, 0}, light_dir[3] = {0, 0, -1};  // along the MuJoCo camera's view
    const std::string xml =
        "<mujoco><size nuser_geom=\"1\"/><statistic extent=\"" + std::to_string(scene.extent_m) +
        "\"/><asset>" + scene.assets + "</asset><worldbody>" + scene.worldbody + extra_world +
        "<body name=\"rig\" mocap=\"true\"><camera name=\"cam0\"/>" +
        sim::onboardLightXml(light_pos, light_dir) + "</body></worldbody></mujoco>";
    model_ = sim::loadModelFromString(xml, "rig.xml");
    sim::applySceneTextures(scene, model_.get());
    data_ = sim::makeData(model_.get());
  }
  CameraRig(const CameraRig&) = delete;
  CameraRig& operator=(const CameraRig&) = delete;

  /// Places the camera: C at p_IC_I with orientation R_IC; runs mj_forward.
  void setPose(const Eigen::Vector3d& p_IC_I, const Eigen::Matrix3d& R_IC) {
    // the MuJoCo camera frame is C rotated by pi about x (y up, looking along -z)
    const Eigen::Matrix3d R_I_mj = R_IC * Eigen::Vector3d(1, -1, -1).asDiagonal();
    const Eigen::Quaterniond q(R_I_mj);
    for (int i = 0; i < 3; ++i) data_->mocap_pos[i] = p_IC_I[i];
    data_->mocap_quat[0] = q.w();
    data_->mocap_quat[1] = q.x();
    data_->mocap_quat[2] = q.y();
    data_->mocap_quat[3] = q.z();
    mj_forward(model_.get(), data_.get());
  }
  /// Looking horizontally along world +x (x_C = -y_I, y_C = -z_I) from `p`.
  void lookAlongX(const Eigen::Vector3d& p) { setPose(p, forwardRotation()); }
  static Eigen::Matrix3d forwardRotation() {
    Eigen::Matrix3d R_IC;
    R_IC << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    return R_IC;
  }

  mjModel* model() { return model_.get(); }
  mjData* data() { return data_.get(); }

 private:
  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
};

}  // namespace rvio::test
