#include "rvio/sim/render/offscreen_renderer.h"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "rvio/sim/world/mujoco_runtime.h"

namespace rvio::sim {

struct OffscreenRenderer::Gl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> client_buffer;  // unused by mjFB_OFFSCREEN, but OSMesa wants one
  mjvScene scene;
  mjrContext con;
  mjvOption opt;
  mjvCamera cam;
  std::vector<unsigned char> rgb;
  std::vector<float> depth;
  bool scene_made = false, con_made = false;
  double fog_density = -1.0, fog_gray = -1.0;  // what GL currently has
  mjModel* model = nullptr;                     // the renderer's own copy

  ~Gl() {
    if (ctx) {
      OSMesaMakeCurrent(ctx, client_buffer.data(), GL_UNSIGNED_BYTE, 4, 4);
      if (con_made) mjr_freeContext(&con);
      if (scene_made) mjv_freeScene(&scene);
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      OSMesaDestroyContext(ctx);
    }
    if (model) mj_deleteModel(model);
  }

  void makeCurrent() {
    if (!OSMesaMakeCurrent(ctx, client_buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
};

namespace {
constexpr int kDecorationGeoms = 500;  // room for decorations besides the model's geoms
}

OffscreenRenderer::OffscreenRenderer(const mjModel* source, const std::string& camera_name,
                                     const PinholeIntrinsics& k, const RenderOptions& options)
    : model_(nullptr), k_(k), options_(options), gl_(std::make_unique<Gl>()) {
  installMujocoHandlers();
  if (k.width <= 0 || k.height <= 0) throw std::invalid_argument("renderer: zero image size");
  if (std::abs(k.fx - k.fy) > 1e-9 * k.fx || std::abs(k.cx - 0.5 * (k.width - 1)) > 1e-9 ||
      std::abs(k.cy - 0.5 * (k.height - 1)) > 1e-9) {
    throw std::invalid_argument(
        "renderer: MuJoCo renders square pixels with the principal point at the image centre "
        "(fx = fy, cx = (W-1)/2, cy = (H-1)/2)");
  }
  const int cam_id = mj_name2id(source, mjOBJ_CAMERA, camera_name.c_str());
  if (cam_id < 0) throw std::invalid_argument("renderer: the model has no camera '" + camera_name + "'");
  gl_->model = model_ = mj_copyModel(nullptr, source);
  mjModel* model = model_;
  // MuJoCo's fovy spans the full image height: tan(fovy / 2) = (H / 2) / fy
  model->cam_fovy[cam_id] = 2.0 * std::atan(0.5 * k.height / k.fy) * 180.0 / M_PI;
  // read by mjr_makeContext
  model->vis.global.offwidth = k.width;
  model->vis.global.offheight = k.height;
  model->vis.quality.offsamples = 0;
  model->vis.quality.shadowsize = 1024;
  model->vis.quality.numslices = std::max(options.slices, 3);
  model->vis.quality.numstacks = std::max(options.stacks, 1);

  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_STENCIL_BITS, 8,           OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                            0};
  gl_->ctx = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!gl_->ctx) throw std::runtime_error("OSMesaCreateContextAttribs failed (no OSMesa?)");
  gl_->client_buffer.assign(4 * 4 * 4, 0);
  gl_->makeCurrent();
  mjv_defaultScene(&gl_->scene);
  mjv_makeScene(model, &gl_->scene, model->ngeom + kDecorationGeoms);
  gl_->scene_made = true;
  mjr_defaultContext(&gl_->con);
  mjr_makeContext(model, &gl_->con, mjFONTSCALE_50);
  gl_->con_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->con);
  const mjrRect max_vp = mjr_maxViewport(&gl_->con);
  if (max_vp.width < k.width || max_vp.height < k.height) {
    throw std::runtime_error("renderer: offscreen buffer smaller than the image");
  }
  mjv_defaultOption(&gl_->opt);
  mjv_defaultCamera(&gl_->cam);
  gl_->cam.type = mjCAMERA_FIXED;
  gl_->cam.fixedcamid = cam_id;
  gl_->rgb.resize(3 * static_cast<size_t>(k.width) * k.height);
}

OffscreenRenderer::~OffscreenRenderer() = default;

int OffscreenRenderer::cameraId() const { return gl_->cam.fixedcamid; }

void OffscreenRenderer::render(mjData* data, RenderedFrame& out, bool with_depth) {
  Gl& g = *gl_;
  g.makeCurrent();
  // clipping planes are fractions of the extent in MuJoCo; read by mjv_updateScene every frame
  model_->vis.map.znear = static_cast<float>(options_.near_m / model_->stat.extent);
  model_->vis.map.zfar = static_cast<float>(options_.far_m / model_->stat.extent);
  mjv_updateScene(model_, data, &g.opt, nullptr, &g.cam, mjCAT_ALL, &g.scene);
  g.scene.flags[mjRND_SHADOW] = options_.shadows ? 1 : 0;
  g.scene.flags[mjRND_SKYBOX] = options_.skybox ? 1 : 0;
  const bool fog = options_.gl_fog_density > 0.0;
  g.scene.flags[mjRND_FOG] = fog ? 1 : 0;
  if (fog && (g.fog_density != options_.gl_fog_density || g.fog_gray != options_.gl_fog_gray)) {
    // mjr_render sets the fog only in mjr_makeContext; set GL's state ourselves (and the colour
    // mjr_render restores at the end of its pass)
    const float c = static_cast<float>(options_.gl_fog_gray);
    for (int i = 0; i < 3; ++i) g.con.fogRGBA[i] = c;
    g.con.fogRGBA[3] = 1.0f;
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, static_cast<float>(options_.gl_fog_density));
    glFogfv(GL_FOG_COLOR, g.con.fogRGBA);
    g.fog_density = options_.gl_fog_density;
    g.fog_gray = options_.gl_fog_gray;
  }
  const mjrRect vp = {0, 0, k_.width, k_.height};
  mjr_render(vp, &g.scene, &g.con);
  if (with_depth) g.depth.resize(static_cast<size_t>(k_.width) * k_.height);
  mjr_readPixels(g.rgb.data(), with_depth ? g.depth.data() : nullptr, vp, &g.con);

  // rows come bottom-up
  const cv::Mat rgb(k_.height, k_.width, CV_8UC3, g.rgb.data());
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  cv::flip(gray, out.gray, 0);
  if (!with_depth) {
    out.depth_m.release();
    return;
  }
  // window depth w in [0, 1] -> z = n f / (f - w (f - n)) (2.2.2: not reversed-Z); w = 1: no hit
  const double n = g.scene.camera[0].frustum_near, f = g.scene.camera[0].frustum_far;
  // the skybox writes depth at 0.7 zfar: anything that far counts as sky
  const double sky_z = 0.65 * f;
  out.depth_m.create(k_.height, k_.width, CV_32FC1);
  for (int v = 0; v < k_.height; ++v) {
    const float* w = g.depth.data() + static_cast<size_t>(k_.height - 1 - v) * k_.width;
    float* z = out.depth_m.ptr<float>(v);
    for (int u = 0; u < k_.width; ++u) {
      const double depth = n * f / (f - w[u] * (f - n));
      z[u] = w[u] >= 1.0f || depth > sky_z ? std::numeric_limits<float>::infinity()
                                           : static_cast<float>(depth);
    }
  }
}

}  // namespace rvio::sim
