#include "rvio/sensors/camera/camera_auto_exposure.h"

#include <algorithm>
#include <cmath>

namespace rvio::sensors {

namespace {
// exposure x linear gain, the factor the signal scales with
double sensitivity(const ExposureSettings& e) {
  return e.exposure_ms * std::pow(10.0, e.gain_db / 20.0);
}

// exposure first, up to its limit; the rest as gain, up to its limit
void allocate(double s, const AutoExposureSettings& a, ExposureSettings& e) {
  e.exposure_ms = std::clamp(s, AutoExposureSettings::kMinExposureMs, a.max_exposure_ms);
  e.gain_db = std::clamp(20.0 * std::log10(s / e.exposure_ms), 0.0, a.max_gain_db);
}
}  // namespace

AutoExposure::AutoExposure(const ExposureSettings& exposure) : current_(exposure) {
  const AutoExposureSettings& a = exposure.auto_exposure;
  current_.exposure_ms =
      std::clamp(exposure.exposure_ms, AutoExposureSettings::kMinExposureMs, a.max_exposure_ms);
  current_.gain_db = std::clamp(exposure.gain_db, 0.0, a.max_gain_db);
}

double AutoExposure::level(const cv::Mat& image8, double black_level_dn) {
  const double span = std::max(255.0 - black_level_dn, 1.0);
  return std::clamp((cv::mean(image8)[0] - black_level_dn) / span, 0.0, 1.0);
}

void AutoExposure::update(const cv::Mat& image8) {
  const AutoExposureSettings& a = current_.auto_exposure;
  const double m = level(image8, current_.black_level_dn);
  if (std::abs(m - a.target) <= AutoExposureSettings::kDeadband * a.target) return;
  // the signal is linear in exposure x gain below saturation: one step would reach the target
  const double stops = std::clamp(std::log2(a.target / std::max(m, 1e-4)), -a.max_step_stops,
                                  a.max_step_stops);
  allocate(sensitivity(current_) * std::exp2(stops), a, current_);
}

}  // namespace rvio::sensors
