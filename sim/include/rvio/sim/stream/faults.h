// Sensor faults of a scenario (`faults:` section), applied by the harness between the sensors and
// the estimators: the estimator is unchanged and sees only a damaged message stream, which it has
// to survive (reject, count, keep running or report divergence). `radvio run` applies them; what
// the injector did goes to metrics.json "faults", what each estimator rejected to "rejected".
//
//   faults:
//     seed: 7                          # drop/duplicate draws (default: the scenario's seed)
//     camera_blackout: {start_s: 10, end_s: 14, mode: black}   # black: uniform 0 frames; drop: none
//     radar_outage: {start_s: 10, end_s: 15}                   # no scan whose stamp is in [start, end)
//     drop: {imu: 0.01, camera: 0.1, radar: 0.1}               # probability a message is lost
//     duplicate: {imu: 0.01, camera: 0.1, radar: 0.1}          # probability it is delivered twice
//     time_offset_s: {camera: 0.02, radar: -0.03}              # added to the stream's stamps
//
// The radar extrinsic prior fault (80° about the radar y axis) is not here: it is the scenario's
// `estimator: {radar_rotation_prior_error_deg: [0, 80, 0]}` (estimator_settings.h).
// Times are seconds of flight, probabilities in [0, 1], offsets in [-0.25, 0.25] s (the estimator
// waits up to max_measurement_latency_s = 0.5 s for late measurements). Drops and duplicates are
// drawn per stream and message index from the counter-based RNG (sensors/random.h), keyed by
// "faults.<stream>.drop" / ".duplicate": the same seed damages the same messages.
// A time offset may reorder the stream; the injector holds messages back by the largest offset and
// releases them in arrival order (message_stream.h), so the fan-out still sees an ordered stream.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "rvio/config/yaml_config.h"
#include "rvio/core/random.h"
#include "rvio/sim/stream/message_stream.h"

namespace rvio::sim {

struct FaultInterval {
  double start_s = 0.0, end_s = 0.0;  ///< [start, end) of flight time
  bool contains(TimeNs t_ns) const;
};

/// The three streams, indexing the per-stream arrays below.
enum FaultStream : int { kFaultImu = 0, kFaultCamera = 1, kFaultRadar = 2 };

struct FaultSettings {
  std::optional<uint64_t> seed;  ///< default: the scenario's seed
  std::optional<FaultInterval> camera_blackout;
  std::string camera_blackout_mode = "black";  ///< black | drop
  std::optional<FaultInterval> radar_outage;
  std::array<double, 3> drop_probability{0.0, 0.0, 0.0};
  std::array<double, 3> duplicate_probability{0.0, 0.0, 0.0};
  std::array<double, 3> time_offset_s{0.0, 0.0, 0.0};  ///< imu entry always 0 (the reference)

  bool any() const;
};

/// Reads the `faults` map (absent: no faults); every problem goes to the reader's diagnostics.
void readFaultSettings(config::MapReader& section, FaultSettings& out);
/// Writes the body of the `faults` map (only what is set).
void writeFaultSettings(YAML::Emitter& out, const FaultSettings& settings);

/// What the injector did, by name (metrics.json "faults"): camera_blackout_images,
/// radar_outage_scans, dropped_{imu,camera,radar}, duplicated_{imu,camera,radar},
/// shifted_{camera,radar} (only those that happened).
using FaultCounts = std::map<std::string, int64_t>;

/// Damages the stream on its way to `downstream`. Call finish() after the last message: it
/// releases what the time-offset reordering still holds.
class FaultInjector : public MessageSink {
 public:
  FaultInjector(const FaultSettings& settings, uint64_t scenario_seed, MessageSink& downstream);

  void onImu(const ImuSample& sample) override;
  void onImage(const Image& image) override;
  void onRadar(const RadarScan& scan) override;
  void finish();

  const FaultCounts& counts() const { return counts_; }

 private:
  struct Held {
    TimeNs arrival_ns = 0;
    int kind = 0;
    uint64_t sequence = 0;
    std::optional<ImuSample> imu;
    std::optional<Image> image;
    std::optional<RadarScan> radar;
    bool operator>(const Held& o) const;
  };
  /// Drop / duplicate draw for message `index` of `stream`: how many copies go on (0, 1, 2).
  int copies(FaultStream stream, uint64_t index, const char* name);
  void hold(Held held, int copies);
  void release(TimeNs before_ns);
  void deliver(const Held& held);

  FaultSettings settings_;
  MessageSink& downstream_;
  std::array<rvio::RandomStream, 3> drop_rng_, duplicate_rng_;
  std::array<uint64_t, 3> index_{0, 0, 0};
  TimeNs hold_ns_ = 0;  ///< largest |time offset|
  std::priority_queue<Held, std::vector<Held>, std::greater<Held>> held_;
  uint64_t sequence_ = 0;
  FaultCounts counts_;
};

}  // namespace rvio::sim
