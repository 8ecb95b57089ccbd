#include "rvio/sim/render/camera_imager.h"

#include <mujoco/mujoco.h>

#include "rvio/sensors/camera/camera_image_model.h"

namespace rvio::sim {

RenderOptions renderOptions(const sensors::CameraSettings& s) {
  RenderOptions o;
  o.shadows = s.shadows;
  o.near_m = s.near_m;
  o.far_m = s.far_m;
  if (s.fog.enabled() && s.fog.model == sensors::FogSettings::Model::kGl) {
    o.gl_fog_density = s.fog.beta();
    o.gl_fog_gray = s.fog.airlight.value_or(0.0);  // without airlight: set before each render
  }
  return o;
}

CameraImager::CameraImager(const mjModel_* model, const std::string& camera_name,
                           const sensors::CameraSettings& settings, uint64_t seed)
    : settings_(settings),
      k_(settings.intrinsics()),
      renderer_(model, camera_name, k_, renderOptions(settings)),
      lighting_(renderer_.model()),
      noise_(seed, camera_name + ".noise"),
      ray_factors_(sensors::rayLengthFactors(k_)) {
  lighting_.apply(settings.lighting);
  if (settings.fog.enabled() && !settings.fog.airlight &&
      settings.fog.model == sensors::FogSettings::Model::kDepth) {
    fog_ = std::make_unique<sensors::FogScattering>(settings.fog, settings.lighting.onboard, k_);
  }
}

void CameraImager::updateFogLight(mjData* data) {
  const sensors::LightingSettings& l = settings_.lighting;
  const mjModel* m = renderer_.model();
  const mjtNum* p = data->cam_xpos + 3 * renderer_.cameraId();
  fog_light_ = lighting_.fogIllumination(data, p);
  fog_light_.uniform += l.ambient;
  fog_light_.directional += l.headlight;
  // the sky lights the fog if nothing covers the camera (the quadrotor's group 3 aside)
  const mjtNum up[3] = {0, 0, 1};
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 1, 1};
  int geom = -1;
  fog_light_.sky = mj_ray(m, data, p, up, groups, 1, -1, &geom) < 0 ? l.sky : 0.0;
  horizon_ = settings_.fog.airlight ? *settings_.fog.airlight
                                    : sensors::horizonRadiance(fog_light_);
}

cv::Mat CameraImager::renderRadiance(mjData_* data) {
  const bool fog = settings_.fog.enabled();
  if (fog) updateFogLight(data);
  if (fog && settings_.fog.model == sensors::FogSettings::Model::kGl) {
    renderer_.options().gl_fog_gray = horizon_;
  }
  renderer_.render(data, frame_, true);
  range_ = frame_.depth_m.mul(ray_factors_);
  cv::Mat radiance = sensors::toRadiance(frame_.gray);
  sensors::fillSky(radiance, range_, settings_.lighting.sky);
  if (settings_.fog.enabled()) {
    if (fog_) {
      fog_->apply(radiance, range_, horizon_);
    } else if (settings_.fog.model == sensors::FogSettings::Model::kDepth) {
      sensors::applyDepthFog(radiance, range_, settings_.fog);
    } else {
      // GL fogged the geometry; the painted sky is at infinite range: pure airlight
      sensors::fillSky(radiance, range_, horizon_);
    }
  }
  return radiance;
}

cv::Mat CameraImager::expose(const std::vector<cv::Mat>& subframes, uint64_t frame_index) const {
  return expose(subframes, frame_index, settings_.exposure);
}

cv::Mat CameraImager::expose(const std::vector<cv::Mat>& subframes, uint64_t frame_index,
                             const sensors::ExposureSettings& exposure) const {
  return sensors::exposeImage(sensors::averageFrames(subframes), exposure, noise_, frame_index);
}

cv::Mat CameraImager::renderImage(mjData_* data, uint64_t frame_index) {
  return expose({renderRadiance(data)}, frame_index);
}

}  // namespace rvio::sim
