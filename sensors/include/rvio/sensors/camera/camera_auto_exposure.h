// The camera's auto-exposure and gain controller (AutoExposureSettings in camera_settings.h):
// a pure function of the frames it is fed, no MuJoCo.
#pragma once

#include <opencv2/core.hpp>

#include "rvio/sensors/camera/camera_settings.h"

namespace rvio::sensors {

/// Auto-exposure and gain (AutoExposureSettings): starts from the exposure's exposure_ms and
/// gain_db (clamped to the limits); update() after each frame sets those of the next.
class AutoExposure {
 public:
  explicit AutoExposure(const ExposureSettings& exposure);
  /// The settings of the next frame.
  const ExposureSettings& current() const { return current_; }
  /// The frame's level: mean DN above black over (255 - black), in [0, 1].
  static double level(const cv::Mat& image8, double black_level_dn);
  /// Feeds the frame exposed with current(): with its level m off the target by more than the
  /// deadband, exposure x gain changes by target / m, at most max_step_stops; exposure first (up
  /// to max_exposure_ms), then gain (up to max_gain_db).
  void update(const cv::Mat& image8);

 private:
  ExposureSettings current_;
};

}  // namespace rvio::sensors
