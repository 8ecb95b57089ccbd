#include "rvio/sim/message_stream.h"

#include <time.h>

#include <exception>
#include <stdexcept>

namespace rvio::sim {

int64_t threadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void MessageFanOut::add(const std::string& name, MessageSink* sink) {
  if (!sink) throw std::invalid_argument("MessageFanOut::add: null sink '" + name + "'");
  sinks_.push_back(sink);
  SinkStats s;
  s.name = name;
  stats_.push_back(s);
}

const SinkStats& MessageFanOut::stats(const std::string& name) const {
  for (const SinkStats& s : stats_) {
    if (s.name == name) return s;
  }
  throw std::out_of_range("MessageFanOut: no sink named '" + name + "'");
}

void MessageFanOut::checkOrder(TimeNs arrival_ns, MessageKind kind) {
  if (arrival_ns < last_arrival_ns_ ||
      (arrival_ns == last_arrival_ns_ && static_cast<int>(kind) < static_cast<int>(last_kind_))) {
    throw std::logic_error("message stream out of order: arrival " + std::to_string(arrival_ns) +
                           " ns after " + std::to_string(last_arrival_ns_) + " ns");
  }
  last_arrival_ns_ = arrival_ns;
  last_kind_ = kind;
  ++messages_;
}

template <typename Call>
void MessageFanOut::deliver(Call call, uint64_t SinkStats::*count, int64_t SinkStats::*cpu) {
  for (size_t i = 0; i < sinks_.size(); ++i) {
    SinkStats& s = stats_[i];
    if (s.failed) continue;
    const int64_t t0 = threadCpuNs();
    try {
      call(*sinks_[i]);
    } catch (const std::exception& e) {
      s.failed = true;
      s.failure = e.what();
    } catch (...) {
      s.failed = true;
      s.failure = "unknown exception";
    }
    s.*cpu += threadCpuNs() - t0;
    ++(s.*count);
  }
}

void MessageFanOut::onImu(const ImuSample& m) {
  checkOrder(arrivalNs(m), MessageKind::kImu);
  deliver([&m](MessageSink& s) { s.onImu(m); }, &SinkStats::imu_samples, &SinkStats::imu_cpu_ns);
}

void MessageFanOut::onImage(const Image& m) {
  checkOrder(arrivalNs(m), MessageKind::kImage);
  deliver([&m](MessageSink& s) { s.onImage(m); }, &SinkStats::images, &SinkStats::image_cpu_ns);
}

void MessageFanOut::onRadar(const RadarScan& m) {
  checkOrder(arrivalNs(m), MessageKind::kRadar);
  deliver([&m](MessageSink& s) { s.onRadar(m); }, &SinkStats::radar_scans,
          &SinkStats::radar_cpu_ns);
}

}  // namespace rvio::sim
