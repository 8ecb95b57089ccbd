#include "rvio/sim/world/world.h"

#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "rvio/core/conventions.h"
#include "rvio/sim/world/mujoco_runtime.h"

namespace rvio::sim {

std::string assembleWorldXml(const scenes::SceneXml& scene, const QuadrotorParams& quad,
                             const SensorMounts& mounts, const WorldOptions& options) {
  const QuadrotorXml q = quadrotorXml(quad, mounts);
  const double extent = scene.extent_m > 0 ? scene.extent_m : 50.0;
  std::ostringstream x;
  x << std::setprecision(17);
  x << "<mujoco model=\"rvio_world\">\n"
    << "<compiler angle=\"radian\"/>\n"
    << "<option timestep=\"" << nsToSeconds(options.step_ns) << "\" integrator=\"Euler\" gravity=\"0 0 "
    << -kGravity << "\"/>\n"
    << "<size nuser_geom=\"1\"/>\n"
    << "<statistic extent=\"" << extent << "\" center=\"0 0 0\"/>\n"
    << "<visual>\n"
    << "  <global offwidth=\"" << mounts.cam0_width << "\" offheight=\"" << mounts.cam0_height
    << "\"/>\n"
    << "  <quality offsamples=\"0\" numslices=\"12\" numstacks=\"4\" shadowsize=\"1024\"/>\n"
    << "  <map znear=\"" << options.znear_m / extent << "\" zfar=\"" << options.zfar_m / extent
    << "\"/>\n"
    << "</visual>\n"
    << "<asset>\n" << scene.assets << "\n</asset>\n"
    << "<worldbody>\n" << scene.worldbody << "\n" << q.body << "</worldbody>\n"
    << "<actuator>\n" << q.actuators << "</actuator>\n"
    << "<sensor>\n" << q.sensors << "</sensor>\n"
    << "</mujoco>\n";
  return x.str();
}

MjModelPtr loadModelFromString(const std::string& xml, const std::string& name) {
  installMujocoHandlers();
  // sizeof(mjVFS) is about 2 MB: always on the heap
  std::unique_ptr<mjVFS, void (*)(mjVFS*)> vfs(static_cast<mjVFS*>(std::malloc(sizeof(mjVFS))),
                                              [](mjVFS* v) {
                                                mj_deleteVFS(v);
                                                std::free(v);
                                              });
  if (!vfs) throw MujocoError("out of memory allocating the MuJoCo VFS");
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw MujocoError("cannot create " + name + " in the MuJoCo VFS");
  }
  const int index = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  MjModelPtr model(mj_loadXML(name.c_str(), vfs.get(), error, sizeof(error)));
  if (!model) throw MujocoError("MuJoCo cannot compile the world model: " + std::string(error));
  return model;
}

void applySceneTextures(const scenes::SceneXml& scene, mjModel* m) {
  for (const scenes::TextureImage& t : scene.textures) {
    const int id = mj_name2id(m, mjOBJ_TEXTURE, t.name.c_str());
    if (id < 0) throw MujocoError("the world model lacks the scene's texture '" + t.name + "'");
    const size_t bytes = static_cast<size_t>(t.width) * t.height * 3;
    if (m->tex_width[id] != t.width || m->tex_height[id] != t.height || t.rgb.size() != bytes) {
      throw MujocoError("texture '" + t.name + "': the scene's texels are " +
                        std::to_string(t.width) + "x" + std::to_string(t.height) +
                        ", the model's texture " + std::to_string(m->tex_width[id]) + "x" +
                        std::to_string(m->tex_height[id]));
    }
    std::memcpy(m->tex_rgb + m->tex_adr[id], t.rgb.data(), bytes);
  }
}

WorldModel::WorldModel(const scenes::SceneXml& scene, const QuadrotorParams& quad,
                       const SensorMounts& mounts, const WorldOptions& options)
    : xml_(assembleWorldXml(scene, quad, mounts, options)),
      model_(loadModelFromString(xml_)),
      quad_(quad),
      mounts_(mounts),
      step_ns_(options.step_ns) {
  applySceneTextures(scene, model_.get());
  const mjModel* m = model_.get();
  quad_body_ = mj_name2id(m, mjOBJ_BODY, "quad");
  imu_site_ = mj_name2id(m, mjOBJ_SITE, "imu");
  cam0_ = mj_name2id(m, mjOBJ_CAMERA, "cam0");
  radar0_site_ = mj_name2id(m, mjOBJ_SITE, "radar0");
  for (int k = 0; k < 4; ++k) {
    thrust_[k] = mj_name2id(m, mjOBJ_ACTUATOR, ("thrust" + std::to_string(k)).c_str());
  }
  if (quad_body_ < 0 || imu_site_ < 0 || cam0_ < 0 || radar0_site_ < 0 || thrust_[3] < 0) {
    throw MujocoError("world model lacks a quadrotor element (quad, imu, cam0, radar0, thrust*)");
  }
  const int joint = mj_name2id(m, mjOBJ_JOINT, "quad_free");
  if (joint < 0 || m->jnt_type[joint] != mjJNT_FREE) {
    throw MujocoError("world model lacks the quadrotor's free joint 'quad_free'");
  }
  qpos_adr_ = m->jnt_qposadr[joint];
  dof_adr_ = m->jnt_dofadr[joint];
}

}  // namespace rvio::sim
