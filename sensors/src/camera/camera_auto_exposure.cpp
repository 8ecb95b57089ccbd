#include "rvio/sensors/camera/camera_auto_exposure.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rvio::sensors {

namespace {
constexpr double kHighlightQuantile = 0.99;  // the highlights: the brightest 1 % of the pixels
constexpr double kSaturated = 0.98;          // a highlight level taken as clipped
constexpr double kHighlightCeiling = 0.9;    // brightening stops with the highlights here
constexpr double kDarkenSaturated = 0.7;     // factor per frame while they are clipped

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

double AutoExposure::highlight(const cv::Mat& image8, double black_level_dn) {
  std::array<int, 256> histogram{};
  for (int v = 0; v < image8.rows; ++v) {
    const uint8_t* p = image8.ptr<uint8_t>(v);
    for (int u = 0; u < image8.cols; ++u) ++histogram[p[u]];
  }
  const double above = (1.0 - kHighlightQuantile) * static_cast<double>(image8.total());
  double count = 0.0;
  int dn = 255;
  for (; dn > 0; --dn) {
    count += histogram[dn];
    if (count > above) break;
  }
  const double span = std::max(255.0 - black_level_dn, 1.0);
  return std::clamp((dn - black_level_dn) / span, 0.0, 1.0);
}

void AutoExposure::update(const cv::Mat& image8) {
  const AutoExposureSettings& a = current_.auto_exposure;
  const double m = level(image8, current_.black_level_dn);
  const double hi = highlight(image8, current_.black_level_dn);
  // the signal is linear in exposure x gain below saturation: one step would reach the target
  double factor = a.target / std::max(m, 1e-4);
  if (hi >= kSaturated) {
    factor = std::min(factor, kDarkenSaturated);  // highlights clipped: how far is unknown
  } else {
    factor = std::min(factor, kHighlightCeiling / std::max(hi, 1e-4));  // keep them unclipped
  }
  if (std::abs(factor - 1.0) <= AutoExposureSettings::kDeadband) return;
  const double stops = std::clamp(std::log2(factor), -a.max_step_stops, a.max_step_stops);
  allocate(sensitivity(current_) * std::exp2(stops), a, current_);
}

}  // namespace rvio::sensors
