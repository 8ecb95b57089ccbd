// The camera on the lockstep clock: 8-bit images at rate_hz, stamped at mid-exposure.
//
// Timing: frame k is exposed over [t_k − T/2, t_k + T/2] around t_k = (k + 1)·period (T the
// exposure time: fixed, or set by the auto-exposure from the frames before, so that the motion
// blur grows with it). Without motion blur it is rendered at the physics step at t_k; with K sub-frames
// (blur_subframes) at the steps at or after t_k − T/2 + (i + ½)·T/K, i = 0..K−1, and the average
// exposed once. The image carries t_k either way.
//
// The renderer (GL context, model copy) is made at the first frame, in the thread that runs the
// clock; the world's model and data are never modified.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rvio/sensors/camera/camera_auto_exposure.h"
#include "rvio/sensors/camera/camera_settings.h"
#include "rvio/sim/render/camera_imager.h"
#include "rvio/sim/world/clock.h"

namespace rvio::sim {

class CameraSensor : public Sensor {
 public:
  using Output = std::function<void(const Image& image)>;

  CameraSensor(const sensors::CameraSettings& settings, uint64_t seed, Output output,
               const std::string& name = "cam0");

  std::string name() const override { return name_; }
  TimeNs nextSampleTime() const override;
  void sample(const WorldSnapshot& snapshot) override;

  /// Mid-exposure time of frame k.
  TimeNs frameTimeNs(uint64_t k) const { return static_cast<TimeNs>(k + 1) * period_ns_; }
  /// Time of sub-frame i of frame k (before rounding up to the physics step).
  TimeNs subframeTimeNs(uint64_t k, int i) const;
  uint64_t framesEmitted() const { return frame_; }
  /// The exposure and gain of the next frame (fixed, or the auto-exposure's).
  const sensors::ExposureSettings& exposure() const;
  const sensors::CameraSettings& settings() const { return settings_; }
  /// Null before the first frame.
  const CameraImager* imager() const { return imager_.get(); }

 private:
  sensors::CameraSettings settings_;
  uint64_t seed_;
  Output output_;
  std::string name_;
  TimeNs period_ns_;
  uint64_t frame_ = 0;
  int subframe_ = 0;
  std::vector<cv::Mat> subframes_;
  std::unique_ptr<CameraImager> imager_;
  std::unique_ptr<sensors::AutoExposure> auto_exposure_;
};

}  // namespace rvio::sim
