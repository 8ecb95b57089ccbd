#include "rvio/sim/stream/message_stream.h"

#include <time.h>

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <thread>

#include "broadcast_queue.h"

namespace rvio::sim {

int64_t threadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

namespace {

void feed(MessageSink& s, const ImuSample& m) { s.onImu(m); }
void feed(MessageSink& s, const Image& m) { s.onImage(m); }
void feed(MessageSink& s, const RadarScan& m) { s.onRadar(m); }

void count(SinkStats& s, const ImuSample&, int64_t cpu_ns) {
  ++s.imu_samples;
  s.imu_cpu_ns += cpu_ns;
}
void count(SinkStats& s, const Image&, int64_t cpu_ns) {
  ++s.images;
  s.image_cpu_ns += cpu_ns;
}
void count(SinkStats& s, const RadarScan&, int64_t cpu_ns) {
  ++s.radar_scans;
  s.radar_cpu_ns += cpu_ns;
}

}  // namespace

struct MessageFanOut::Workers {
  Workers(size_t threads, size_t capacity) : queue(capacity, threads) {}
  BroadcastQueue queue;
  std::vector<std::thread> threads;
};

MessageFanOut::MessageFanOut(int worker_threads) : worker_threads_(worker_threads) {
  if (worker_threads < 0) {
    throw std::invalid_argument("MessageFanOut: worker_threads must be >= 0, got " +
                                std::to_string(worker_threads));
  }
}

MessageFanOut::~MessageFanOut() { finish(); }

void MessageFanOut::add(const std::string& name, MessageSink* sink) {
  if (!sink) throw std::invalid_argument("MessageFanOut::add: null sink '" + name + "'");
  if (messages_ > 0) throw std::logic_error("MessageFanOut::add: '" + name + "' after the stream began");
  sinks_.push_back(sink);
  SinkStats s;
  s.name = name;
  stats_.push_back(s);
}

const std::vector<SinkStats>& MessageFanOut::stats() const {
  if (workers_) throw std::logic_error("MessageFanOut: stats read while worker threads run");
  return stats_;
}

const SinkStats& MessageFanOut::stats(const std::string& name) const {
  for (const SinkStats& s : stats()) {
    if (s.name == name) return s;
  }
  throw std::out_of_range("MessageFanOut: no sink named '" + name + "'");
}

void MessageFanOut::checkOrder(TimeNs arrival_ns, MessageKind kind) {
  if (finished_) throw std::logic_error("MessageFanOut: a message after finish()");
  if (arrival_ns < last_arrival_ns_ ||
      (arrival_ns == last_arrival_ns_ && static_cast<int>(kind) < static_cast<int>(last_kind_))) {
    throw std::logic_error("message stream out of order: arrival " + std::to_string(arrival_ns) +
                           " ns after " + std::to_string(last_arrival_ns_) + " ns");
  }
  last_arrival_ns_ = arrival_ns;
  last_kind_ = kind;
  ++messages_;
}

template <typename M>
void MessageFanOut::deliver(size_t i, const M& m) {
  SinkStats& s = stats_[i];
  if (s.failed) return;
  const int64_t t0 = threadCpuNs();
  try {
    feed(*sinks_[i], m);
  } catch (const std::exception& e) {
    s.failed = true;
    s.failure = e.what();
  } catch (...) {
    s.failed = true;
    s.failure = "unknown exception";
  }
  count(s, m, threadCpuNs() - t0);
}

void MessageFanOut::startWorkers() {
  const size_t n = std::min<size_t>(worker_threads_, sinks_.size());
  // ~25 images of look-ahead at 200 Hz IMU / 20 Hz camera: bounded memory, few producer stalls
  workers_ = std::make_unique<Workers>(n, 256);
  for (size_t w = 0; w < n; ++w) {
    workers_->threads.emplace_back([this, w, n] {
      BroadcastQueue& q = workers_->queue;
      while (const Message* m = q.next(w)) {
        for (size_t i = w; i < sinks_.size(); i += n) {
          std::visit([&](const auto& message) { deliver(i, message); }, *m);
        }
        q.release(w);
      }
    });
  }
}

template <typename M>
void MessageFanOut::dispatch(const M& m) {
  if (worker_threads_ == 0 || sinks_.empty()) {
    for (size_t i = 0; i < sinks_.size(); ++i) deliver(i, m);
    return;
  }
  if (!workers_) startWorkers();
  workers_->queue.push(Message(m));
}

void MessageFanOut::finish() {
  finished_ = true;
  if (!workers_) return;
  workers_->queue.close();
  for (std::thread& t : workers_->threads) t.join();
  workers_.reset();
}

void MessageFanOut::onImu(const ImuSample& m) {
  checkOrder(arrivalNs(m), MessageKind::kImu);
  dispatch(m);
}

void MessageFanOut::onImage(const Image& m) {
  checkOrder(arrivalNs(m), MessageKind::kImage);
  dispatch(m);
}

void MessageFanOut::onRadar(const RadarScan& m) {
  checkOrder(arrivalNs(m), MessageKind::kRadar);
  dispatch(m);
}

}  // namespace rvio::sim
