// radvio record SCENARIO.yaml --out DATASET: fly a scenario and write its sensor stream and
// ground truth as a dataset folder (EuRoC/ASL layout, rvio/sim/dataset.h).
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "command.h"
#include "option_checks.h"
#include "record_rosbag.h"
#include "run_common.h"
#include "rvio/sim/harness/live_run.h"

namespace rvio::tools {
namespace {

struct RecordArgs {
  std::string scenario_file, out;
  std::optional<uint64_t> seed;
  int png_compression = sim::DatasetWriter::kDefaultPngCompressionLevel;
  bool force = false;
  std::string format = "dataset";
  std::optional<std::string> bag_config;
};

int runRecord(const RecordArgs& args) {
  sim::Scenario scenario = sim::loadScenario(args.scenario_file);
  if (scenario.faults.any()) {
    std::printf("note: the recording is the undamaged stream; dataset.yaml keeps the "
                "scenario's faults:, which radvio replay applies (--no-faults: it does not)\n");
  }
  if (args.seed) scenario.seed = *args.seed;
  if (args.format == "rosbag") {
    // a bag is one file: never written over without --force, and never a folder or a device
    std::error_code ec;
    const auto status = std::filesystem::symlink_status(args.out, ec);
    if (std::filesystem::exists(status)) {
      if (!std::filesystem::is_regular_file(status)) {
        throw std::runtime_error(args.out + ": exists and is not a bag file; give a new file name");
      }
      if (!args.force) {
        throw std::runtime_error(args.out + ": exists; --force writes over it");
      }
    }
    return recordRosbag(scenario, args.out, args.bag_config);
  }
  // a folder holding anything we did not write is refused: record never removes a dataset
  eval::OutputFolder folder = claimFolder(args.out, args.force, "dataset folder");
  const std::string& dir = args.out;
  // dataset.yaml needs the flight's length and duration: written again after the flight
  sim::DatasetWriter writer(dir, sim::DatasetInfo{}, sim::scenarioCalibration(scenario),
                            args.png_compression);
  const sim::FlightRecord flight = sim::flyScenario(scenario, writer);
  for (const sim::GroundTruthState& g : flight.ground_truth) writer.addGroundTruth(g);
  writer.finish();
  sim::writeDatasetInfo(dir, sim::datasetInfo(scenario, flight));
  folder.complete();
  const double minutes = flight.duration_s / 60.0;
  std::printf("%s: %.1f s flown in %.1f s wall (%.2fx real time); %llu IMU samples, %llu images, "
              "%llu radar scans; %.1f MB (%.1f MB per minute of flight)\n",
              dir.c_str(), flight.duration_s, flight.wall_s, flight.realTimeFactor(),
              static_cast<unsigned long long>(flight.imu_samples),
              static_cast<unsigned long long>(flight.images),
              static_cast<unsigned long long>(flight.radar_scans), writer.bytesWritten() / 1e6,
              minutes > 0 ? writer.bytesWritten() / 1e6 / minutes : 0.0);
  return 0;
}

CommandRun defineRecord(CLI::App& cmd) {
  auto args = std::make_shared<RecordArgs>();
  cmd.footer("Fly a scenario and record it as a dataset folder: imu0/, cam0/ (PNG images),\n"
             "radar0/, state_groundtruth_estimate0/, Kalibr-style YAML calibration\n"
             "(docs/datasets.md). radvio replay runs the estimator on it without the simulator.");
  addScenarioArgument(cmd, args->scenario_file, "the scenario file");
  cmd.add_option("--out", args->out, "the dataset folder to write")
      ->type_name("DATASET")
      ->required();
  addSeedOption(cmd, args->seed);
  addForceOption(cmd, args->force);
  cmd.add_option("--png-compression", args->png_compression,
                 "0 (default): images stored uncompressed in their PNGs, fastest\n"
                 "replay; 1-12: deflated (libdeflate's levels), ~40 % smaller\n"
                 "folder, ~1 ms more per frame")
      ->type_name("LEVEL")
      ->check(integerIn(0, sim::DatasetWriter::kMaxPngCompressionLevel));
  cmd.add_option("--format", args->format,
                 "dataset (default): the dataset folder; rosbag: one ROS 1 bag\n"
                 "file, --out RUN.bag (docs/ros.md)")
      ->type_name("FORMAT")
      ->check(CLI::IsMember({"dataset", "rosbag"}));
  cmd.add_option("--bag-config", args->bag_config,
                 "with --format rosbag: the bag's topics and frames (a layout\n"
                 "file, docs/ros.md; default: the radvio layout)")
      ->type_name("MAP.yaml");
  return [args] { return runRecord(*args); };
}

const CommandRegistration reg{"record", &defineRecord};

}  // namespace
}  // namespace rvio::tools
