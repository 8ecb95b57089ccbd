// The simulator side of the camera: renders radiance with the scenario's lighting and fog, and
// turns (sub-)frames into the 8-bit image with the sensors' image model.
//
//   render (own model copy, lights applied) -> radiance r = gray / 255 -> sky painted where
//   nothing was hit -> fog: Koschmieder on the range plus the onboard light's glow (depth model)
//   or GL's e^{-βz} (gl model), its airlight from the light reaching the camera's position
//   -> [K sub-frames averaged: motion blur] -> exposure, gain, shot + read noise -> CV_8UC1.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "rvio/sensors/camera/camera_image_model.h"
#include "rvio/sensors/camera/camera_settings.h"
#include "rvio/core/random.h"
#include "rvio/sim/render/offscreen_renderer.h"
#include "rvio/sim/world/scene_lighting.h"

namespace rvio::sim {

class CameraImager {
 public:
  /// `model` is copied by the renderer; noise streams are keyed by (seed, "<camera>.noise").
  CameraImager(const mjModel_* model, const std::string& camera_name,
               const sensors::CameraSettings& settings, uint64_t seed);

  /// Radiance (CV_32FC1, [0, 1]) of one instant: call with a forwarded mjData.
  cv::Mat renderRadiance(mjData_* data);
  /// The 8-bit image of frame `frame_index` from its sub-frame radiances (one: no blur), with the
  /// settings' exposure or the one given (auto-exposure).
  cv::Mat expose(const std::vector<cv::Mat>& subframes, uint64_t frame_index) const;
  cv::Mat expose(const std::vector<cv::Mat>& subframes, uint64_t frame_index,
                 const sensors::ExposureSettings& exposure) const;
  /// renderRadiance + expose for a single instant.
  cv::Mat renderImage(mjData_* data, uint64_t frame_index);

  /// The last raw render (gray before the image model, metric z-depth).
  const RenderedFrame& lastRender() const { return frame_; }
  /// Range of each pixel of the last render, m (+inf: nothing hit).
  const cv::Mat& lastRange() const { return range_; }
  /// The light that reached the fog at the last render, and its L_inf (the airlight when set).
  const sensors::FogIllumination& lastFogIllumination() const { return fog_light_; }
  double lastHorizonRadiance() const { return horizon_; }
  const sensors::CameraSettings& settings() const { return settings_; }
  const PinholeIntrinsics& intrinsics() const { return k_; }
  OffscreenRenderer& renderer() { return renderer_; }

 private:
  sensors::CameraSettings settings_;
  PinholeIntrinsics k_;
  OffscreenRenderer renderer_;
  SceneLighting lighting_;
  rvio::RandomStream noise_;
  RenderedFrame frame_;
  cv::Mat ray_factors_;  // range = z-depth * factor, per pixel
  cv::Mat range_;
  std::unique_ptr<sensors::FogScattering> fog_;  // depth fog lit by the scene (no airlight set)
  sensors::FogIllumination fog_light_;
  double horizon_ = 0.0;
  void updateFogLight(mjData_* data);
};

/// Render options from the camera settings (shadows, clipping, GL fog).
RenderOptions renderOptions(const sensors::CameraSettings& settings);

}  // namespace rvio::sim
