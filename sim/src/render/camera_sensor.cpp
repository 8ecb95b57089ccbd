#include "rvio/sim/render/camera_sensor.h"

#include <cmath>
#include <stdexcept>

namespace rvio::sim {

CameraSensor::CameraSensor(const sensors::CameraSettings& settings, uint64_t seed, Output output,
                           const std::string& name)
    : settings_(settings),
      seed_(seed),
      output_(std::move(output)),
      name_(name),
      period_ns_(settings.periodNs()) {
  if (period_ns_ <= 0) throw std::invalid_argument(name + ": rate_hz must be > 0");
  if (settings.blur_subframes < 1) throw std::invalid_argument(name + ": blur_subframes must be >= 1");
  if (settings.exposure.auto_exposure.enabled) {
    auto_exposure_ = std::make_unique<sensors::AutoExposure>(settings.exposure);
  }
}

const sensors::ExposureSettings& CameraSensor::exposure() const {
  return auto_exposure_ ? auto_exposure_->current() : settings_.exposure;
}

TimeNs CameraSensor::subframeTimeNs(uint64_t k, int i) const {
  const int n = settings_.blur_subframes;
  if (n == 1) return frameTimeNs(k);
  const double exposure_ns = exposure().exposure_ms * 1e6;
  return frameTimeNs(k) +
         static_cast<TimeNs>(std::llround(exposure_ns * ((i + 0.5) / n - 0.5)));
}

TimeNs CameraSensor::nextSampleTime() const { return subframeTimeNs(frame_, subframe_); }

void CameraSensor::sample(const WorldSnapshot& snapshot) {
  if (!imager_) {
    imager_ = std::make_unique<CameraImager>(snapshot.model, name_, settings_, seed_);
  }
  subframes_.push_back(imager_->renderRadiance(snapshot.data));
  if (++subframe_ < settings_.blur_subframes) return;
  Image image;
  image.t_ns = frameTimeNs(frame_);
  const sensors::ExposureSettings& e = exposure();
  image.gray = imager_->expose(subframes_, frame_, e);
  image.exposure_ms = e.exposure_ms;
  image.gain_db = e.gain_db;
  if (auto_exposure_) auto_exposure_->update(image.gray);
  subframes_.clear();
  subframe_ = 0;
  ++frame_;
  if (output_) output_(image);
}

}  // namespace rvio::sim
