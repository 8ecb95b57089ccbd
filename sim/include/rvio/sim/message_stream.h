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

#include "rvio/messages.h"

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
class MessageFanOut : public MessageSink {
 public:
  /// `sink` must outlive the fan-out.
  void add(const std::string& name, MessageSink* sink);

  void onImu(const ImuSample& sample) override;
  void onImage(const Image& image) override;
  void onRadar(const RadarScan& scan) override;

  const std::vector<SinkStats>& stats() const { return stats_; }
  const SinkStats& stats(const std::string& name) const;
  uint64_t messages() const { return messages_; }

 private:
  void checkOrder(TimeNs arrival_ns, MessageKind kind);
  template <typename Call>
  void deliver(Call call, uint64_t SinkStats::*count, int64_t SinkStats::*cpu);

  std::vector<MessageSink*> sinks_;
  std::vector<SinkStats> stats_;
  TimeNs last_arrival_ns_ = INT64_MIN;
  MessageKind last_kind_ = MessageKind::kImu;
  uint64_t messages_ = 0;
};

}  // namespace rvio::sim
