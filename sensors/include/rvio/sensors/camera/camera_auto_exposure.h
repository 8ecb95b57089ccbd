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
  /// The frame's highlights: its 99th percentile DN above black over (255 - black), in [0, 1].
  static double highlight(const cv::Mat& image8, double black_level_dn);
  /// Feeds the frame exposed with current(). Exposure x gain scales by f = target / m (m: the
  /// level), except that the highlights stay unclipped: f <= 0.9 / highlight, and f <= 0.7 while
  /// they are clipped (highlight >= 0.98); a bright spot on black (an onboard light's glow in the
  /// dark) so ends below saturation instead of white. No change while |f - 1| <= the deadband;
  /// at most max_step_stops per frame; exposure first (up to max_exposure_ms), then gain (up to
  /// max_gain_db).
  void update(const cv::Mat& image8);

 private:
  ExposureSettings current_;
};

}  // namespace rvio::sensors
