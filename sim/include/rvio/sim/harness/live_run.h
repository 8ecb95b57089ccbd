// A scenario flown live: physics, controller and every sensor on the lockstep clock, the sensors'
// messages emitted into one MessageSink (message_stream.h) in arrival order — the source of
// `radvio run` (into a RunPipeline) and of `radvio record` (into a DatasetWriter).
//
// Sensors are added to the clock in the order IMU, camera, radar, so that messages of equal arrival
// time come in the stream's order; ground truth is recorded beside, at groundtruth_rate_hz, with
// the IMU's true biases.
#pragma once

#include <functional>
#include <vector>

#include "rvio/eval/run_folder.h"
#include "rvio/sim/stream/dataset.h"
#include "rvio/sim/harness/scenario.h"

namespace rvio::sim {

struct FlightProgress {
  double sim_s = 0, total_s = 0;  ///< simulated so far, of the whole flight
  double wall_s = 0;              ///< wall time of the flight loop so far
};

struct FlightRecord {
  DatasetCalibration calibration;               ///< what the estimator is told
  std::vector<GroundTruthState> ground_truth;   ///< at groundtruth_rate_hz
  double duration_s = 0, wall_s = 0, length_m = 0;
  uint64_t imu_samples = 0, images = 0, radar_scans = 0;
  FlightStats stats;

  double realTimeFactor() const { return wall_s > 0 ? duration_s / wall_s : 0.0; }
};

/// The calibration of the scenario's sensors: IMU noise, camera intrinsics and mount (if the
/// scenario has a camera), radar parameters and mount.
DatasetCalibration scenarioCalibration(const Scenario& scenario);

/// Flies the scenario, emitting every message into `stream`; `progress` (if set) is called about
/// once per simulated second.
FlightRecord flyScenario(const Scenario& scenario, MessageSink& stream,
                         const std::function<void(const FlightProgress&)>& progress = {});

/// dataset.yaml of a recording of the flight.
DatasetInfo datasetInfo(const Scenario& scenario, const FlightRecord& flight);
/// The run's ground truth, length, duration, real-time factor and radar extrinsic truth for the
/// run folder (configurations not filled).
eval::RunOutput runOutput(const std::string& name, const DatasetInfo& info,
                          const DatasetCalibration& calibration,
                          const std::vector<GroundTruthState>& ground_truth,
                          std::optional<double> real_time_factor);

}  // namespace rvio::sim
