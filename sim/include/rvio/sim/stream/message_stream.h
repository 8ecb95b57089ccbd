// The message stream of a run: the clock's sensors (or a dataset on disk) emit ImuSample, Image and
// RadarScan into one time-ordered stream; MessageFanOut feeds that one stream to every estimator
// configuration (render once, estimate N times) and times each consumer.
//
// Order. A message is available at its arrival time: an IMU sample and an image at their stamp, a
// radar scan at mid-chirp (RadarScan::midChirpNs(), the physics step that produced it). At equal
// arrival times the order is IMU, image, radar (the order the run adds its sensors to the clock).
// A dataset replays in exactly this order, which makes replay equal to the live run.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rvio/core/messages.h"

namespace rvio::sim {

/// Rank of a message kind at equal arrival times.
enum class MessageKind : int { kImu = 0, kImage = 1, kRadar = 2 };

inline TimeNs arrivalNs(const ImuSample& m) { return m.t_ns; }
inline TimeNs arrivalNs(const Image& m) { return m.t_ns; }
inline TimeNs arrivalNs(const RadarScan& m) { return m.midChirpNs(); }

/// Whoever consumes the stream: an estimator configuration, a dataset writer, a recorder.
class MessageSink {
 public:
  virtual ~MessageSink() = default;
  virtual void onImu(const ImuSample& sample) = 0;
  virtual void onImage(const Image& image) = 0;
  virtual void onRadar(const RadarScan& scan) = 0;
};

/// Thread CPU time of the calling thread, ns (CLOCK_THREAD_CPUTIME_ID): the cost of a call
/// without the time other processes on the machine take.
int64_t threadCpuNs();

/// What one consumer of a fan-out cost and whether it threw.
struct SinkStats {
  std::string name;
  uint64_t imu_samples = 0, images = 0, radar_scans = 0;
  int64_t imu_cpu_ns = 0, image_cpu_ns = 0, radar_cpu_ns = 0;
  bool failed = false;
  std::string failure;  ///< what() of the exception that stopped it

  double msPerImage() const { return images ? image_cpu_ns * 1e-6 / images : 0.0; }
  double msPerRadarScan() const { return radar_scans ? radar_cpu_ns * 1e-6 / radar_scans : 0.0; }
};

/// Feeds every message to every sink, in the order the sinks were added. Checks that the stream is
/// in arrival order (std::logic_error otherwise: a harness bug, not a result). A sink that throws
/// is marked failed with the reason and gets no more messages; the others go on.
///
/// Threads. With worker_threads == 0 every sink runs on the caller's thread. With N > 0 the sinks
/// are spread over N worker threads (sink i on worker i % N) and the caller only enqueues the
/// message (a bounded queue; images are shared, not copied), so it can read and decode the next
/// messages meanwhile. Each sink still gets every message in stream order on one thread, so
/// independent sinks (the estimator configurations) produce the same bits as without threads.
/// Call finish() before reading stats() or the sinks' results.
class MessageFanOut : public MessageSink {
 public:
  explicit MessageFanOut(int worker_threads = 0);
  ~MessageFanOut() override;
  MessageFanOut(const MessageFanOut&) = delete;
  MessageFanOut& operator=(const MessageFanOut&) = delete;

  /// `sink` must outlive the fan-out. Sinks are added before the first message.
  void add(const std::string& name, MessageSink* sink);
  /// Waits until every sink has taken every message and stops the workers (no-op without them).
  /// No message may follow.
  void finish();
  int workerThreads() const { return worker_threads_; }
  bool running() const { return workers_ != nullptr; }

  void onImu(const ImuSample& sample) override;
  void onImage(const Image& image) override;
  void onRadar(const RadarScan& scan) override;

  /// Throw std::logic_error while worker threads run (call finish() first).
  const std::vector<SinkStats>& stats() const;
  const SinkStats& stats(const std::string& name) const;
  uint64_t messages() const { return messages_; }

 private:
  struct Workers;
  void checkOrder(TimeNs arrival_ns, MessageKind kind);
  template <typename M>
  void deliver(size_t sink, const M& message);
  template <typename M>
  void dispatch(const M& message);
  void startWorkers();

  int worker_threads_ = 0;
  std::vector<MessageSink*> sinks_;
  std::vector<SinkStats> stats_;
  TimeNs last_arrival_ns_ = INT64_MIN;
  MessageKind last_kind_ = MessageKind::kImu;
  uint64_t messages_ = 0;
  bool finished_ = false;
  std::unique_ptr<Workers> workers_;  // while worker threads run
};

}  // namespace rvio::sim
