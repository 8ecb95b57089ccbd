// The estimating half of `radvio run` and `radvio replay`: one message stream in, every
// configuration fed through one MessageFanOut, the run folder out. Live runs and replays differ
// only in where the stream and the ground truth come from, so their estimates are identical.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rvio/eval/run_folder.h"
#include "rvio/sim/pipeline/configuration_run.h"

namespace rvio::sim {

class RunPipeline : public MessageSink {
 public:
  /// Builds every configuration from `calibration`; one that cannot be built is recorded as failed
  /// with the reason. Throws std::invalid_argument for an unknown configuration name.
  /// `worker_threads` > 0 runs the configurations on that many threads (MessageFanOut): the same
  /// estimates, and the caller's thread is free to read and decode the stream; call finish()
  /// after the last message.
  RunPipeline(const std::vector<std::string>& configurations,
              const DatasetCalibration& calibration,
              const EstimatorSettings& settings = {}, int worker_threads = 0);
  ~RunPipeline() override;

  /// Every configuration with vision writes its feature images into
  /// RUN_DIR/features/<configuration>/<t_ns>.png (ConfigurationRun::saveFeatureImages).
  void saveFeatureImages(const std::string& run_dir);

  /// A consumer that is not a configuration (e.g. a DatasetWriter): fed after them, not scored.
  void addPassenger(const std::string& name, MessageSink* sink);

  void onImu(const ImuSample& sample) override { fan_.onImu(sample); }
  void onImage(const Image& image) override { fan_.onImage(image); }
  void onRadar(const RadarScan& scan) override { fan_.onRadar(scan); }

  /// Waits for the worker threads to take every message (no-op without them).
  void finish() { fan_.finish(); }

  const MessageFanOut& fanOut() const { return fan_; }
  /// Thrown-in failure reasons of the configurations ("" for those still running).
  std::string failureOf(const std::string& configuration) const;

  /// The configurations' outputs, with per-image / per-scan CPU cost from the fan-out (after
  /// finish(); std::logic_error while worker threads run).
  std::vector<eval::ConfigurationOutput> outputs() const;

 private:
  struct Entry {
    std::string name;
    std::unique_ptr<ConfigurationRun> run;  // null: could not be built
    std::string build_failure;
  };
  std::vector<Entry> entries_;
  MessageFanOut fan_;
};

/// Writes DIR (the run folder): eval::writeRunFolder, then marks each configuration that threw or
/// could not be built as failed with its reason and rewrites metrics.json. Returns the metrics.
eval::RunMetrics writeRunResults(const std::string& dir, eval::RunOutput run,
                                 const RunPipeline& pipeline);

/// Ground truth states as a TUM trajectory.
eval::Trajectory groundTruthTrajectory(const std::vector<GroundTruthState>& states);

}  // namespace rvio::sim
