#include "rvio/sim/render/camera_imager.h"

#include "rvio/sensors/camera/camera_image_model.h"

namespace rvio::sim {

RenderOptions renderOptions(const sensors::CameraSettings& s) {
  RenderOptions o;
  o.shadows = s.shadows;
  o.near_m = s.near_m;
  o.far_m = s.far_m;
  if (s.fog.enabled() && s.fog.model == sensors::FogSettings::Model::kGl) {
    o.gl_fog_density = s.fog.beta();
    o.gl_fog_gray = s.fog.airlight;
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
}

cv::Mat CameraImager::renderRadiance(mjData_* data) {
  renderer_.render(data, frame_, true);
  range_ = frame_.depth_m.mul(ray_factors_);
  cv::Mat radiance = sensors::toRadiance(frame_.gray);
  sensors::fillSky(radiance, range_, settings_.lighting.sky);
  if (settings_.fog.enabled()) {
    if (settings_.fog.model == sensors::FogSettings::Model::kDepth) {
      sensors::applyDepthFog(radiance, range_, settings_.fog);
    } else {
      // GL fogged the geometry; the painted sky is at infinite range: pure airlight
      sensors::fillSky(radiance, range_, settings_.fog.airlight);
    }
  }
  return radiance;
}

cv::Mat CameraImager::expose(const std::vector<cv::Mat>& subframes, uint64_t frame_index) const {
  return sensors::exposeImage(sensors::averageFrames(subframes), settings_.exposure, noise_,
                              frame_index);
}

cv::Mat CameraImager::renderImage(mjData_* data, uint64_t frame_index) {
  return expose({renderRadiance(data)}, frame_index);
}

}  // namespace rvio::sim
