// The simulator side of the camera: renders radiance with the scenario's lighting and fog, and
// turns (sub-)frames into the 8-bit image with the sensors' image model.
//
//   render (own model copy, lights applied) -> radiance r = gray / 255 -> sky painted where
//   nothing was hit -> fog: Koschmieder on the range (depth model) or GL's e^{-βz} (gl model)
//   -> [K sub-frames averaged: motion blur] -> exposure, gain, shot + read noise -> CV_8UC1.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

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
  /// The 8-bit image of frame `frame_index` from its sub-frame radiances (one: no blur).
  cv::Mat expose(const std::vector<cv::Mat>& subframes, uint64_t frame_index) const;
  /// renderRadiance + expose for a single instant.
  cv::Mat renderImage(mjData_* data, uint64_t frame_index);

  /// The last raw render (gray before the image model, metric z-depth).
  const RenderedFrame& lastRender() const { return frame_; }
  /// Range of each pixel of the last render, m (+inf: nothing hit).
  const cv::Mat& lastRange() const { return range_; }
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
};

/// Render options from the camera settings (shadows, clipping, GL fog).
RenderOptions renderOptions(const sensors::CameraSettings& settings);

}  // namespace rvio::sim
