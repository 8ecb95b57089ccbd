#include <opencv2/core.hpp>

#include "rvio/sim/stream/faults.h"

namespace rvio::sim {

namespace {
const char* const kStreamNames[3] = {"imu", "camera", "radar"};
}

FaultInjector::FaultInjector(const FaultSettings& settings, uint64_t scenario_seed,
                             MessageSink& downstream)
    : settings_(settings),
      downstream_(downstream),
      drop_rng_{rvio::RandomStream(settings.seed.value_or(scenario_seed), "faults.imu.drop"),
                rvio::RandomStream(settings.seed.value_or(scenario_seed), "faults.camera.drop"),
                rvio::RandomStream(settings.seed.value_or(scenario_seed), "faults.radar.drop")},
      duplicate_rng_{
          rvio::RandomStream(settings.seed.value_or(scenario_seed), "faults.imu.duplicate"),
          rvio::RandomStream(settings.seed.value_or(scenario_seed), "faults.camera.duplicate"),
          rvio::RandomStream(settings.seed.value_or(scenario_seed), "faults.radar.duplicate")} {
  for (double offset : settings.time_offset_s) {
    hold_ns_ = std::max(hold_ns_, std::abs(secondsToNs(offset)));
  }
}

bool FaultInjector::Held::operator>(const Held& o) const {
  if (arrival_ns != o.arrival_ns) return arrival_ns > o.arrival_ns;
  if (kind != o.kind) return kind > o.kind;
  return sequence > o.sequence;
}

int FaultInjector::copies(FaultStream stream, uint64_t index, const char* name) {
  const std::string suffix = std::string("_") + name;
  if (drop_rng_[stream].uniform(index) < settings_.drop_probability[stream]) {
    ++counts_["dropped" + suffix];
    return 0;
  }
  if (duplicate_rng_[stream].uniform(index) < settings_.duplicate_probability[stream]) {
    ++counts_["duplicated" + suffix];
    return 2;
  }
  return 1;
}

void FaultInjector::onImu(const ImuSample& sample) {
  const int n = copies(kFaultImu, index_[kFaultImu]++, kStreamNames[kFaultImu]);
  Held h;
  h.arrival_ns = arrivalNs(sample);
  h.kind = static_cast<int>(MessageKind::kImu);
  h.imu = sample;
  hold(std::move(h), n);
  release(arrivalNs(sample) - hold_ns_);
}

void FaultInjector::onImage(const Image& image) {
  const TimeNs now = arrivalNs(image);
  const uint64_t index = index_[kFaultCamera]++;
  if (settings_.camera_blackout && settings_.camera_blackout->contains(image.t_ns)) {
    ++counts_["camera_blackout_images"];
    if (settings_.camera_blackout_mode == "drop") return release(now - hold_ns_);
  }
  const int n = copies(kFaultCamera, index, kStreamNames[kFaultCamera]);
  Held h;
  h.image = Image{image.t_ns, image.gray};
  if (settings_.camera_blackout && settings_.camera_blackout->contains(image.t_ns)) {
    // a covered lens; a new buffer (assigning Mat::zeros would write into the shared one)
    h.image->gray = cv::Mat(image.gray.size(), image.gray.type(), cv::Scalar(0));
  }
  const TimeNs offset = secondsToNs(settings_.time_offset_s[kFaultCamera]);
  if (offset != 0) {
    h.image->t_ns += offset;
    ++counts_["shifted_camera"];
  }
  h.arrival_ns = arrivalNs(*h.image);
  h.kind = static_cast<int>(MessageKind::kImage);
  hold(std::move(h), n);
  release(now - hold_ns_);
}

void FaultInjector::onRadar(const RadarScan& scan) {
  const TimeNs now = arrivalNs(scan);
  const uint64_t index = index_[kFaultRadar]++;
  if (settings_.radar_outage && settings_.radar_outage->contains(scan.t_ns)) {
    ++counts_["radar_outage_scans"];
    return release(now - hold_ns_);
  }
  const int n = copies(kFaultRadar, index, kStreamNames[kFaultRadar]);
  Held h;
  h.radar = scan;
  const TimeNs offset = secondsToNs(settings_.time_offset_s[kFaultRadar]);
  if (offset != 0) {
    h.radar->t_ns += offset;
    ++counts_["shifted_radar"];
  }
  h.arrival_ns = arrivalNs(*h.radar);
  h.kind = static_cast<int>(MessageKind::kRadar);
  hold(std::move(h), n);
  release(now - hold_ns_);
}

void FaultInjector::hold(Held held, int n) {
  for (int i = 0; i < n; ++i) {
    held.sequence = sequence_++;
    if (hold_ns_ == 0) {
      deliver(held);  // no reordering possible: pass straight through
    } else {
      held_.push(held);
    }
  }
}

void FaultInjector::release(TimeNs before_ns) {
  // every later message arrives at >= (its true arrival − hold) > before_ns
  while (!held_.empty() && held_.top().arrival_ns < before_ns) {
    const Held h = held_.top();
    held_.pop();
    deliver(h);
  }
}

void FaultInjector::finish() {
  while (!held_.empty()) {
    const Held h = held_.top();
    held_.pop();
    deliver(h);
  }
}

void FaultInjector::deliver(const Held& h) {
  if (h.imu) downstream_.onImu(*h.imu);
  if (h.image) downstream_.onImage(*h.image);
  if (h.radar) downstream_.onRadar(*h.radar);
}

}  // namespace rvio::sim
