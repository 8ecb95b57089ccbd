// radvio record SCENARIO.yaml --out DATASET: fly a scenario and write its sensor stream and
// ground truth as a dataset folder (EuRoC/ASL layout, rvio/sim/dataset.h).
#include <iostream>

#include "args.h"
#include "command.h"
#include "rvio/config/yaml_config.h"
#include "rvio/sim/harness/live_run.h"

namespace rvio::tools {
namespace {

int runRecord(const std::vector<std::string>& args) {
  ArgParser p("radvio record",
              "Fly a scenario and record it as a dataset folder: imu0/, cam0/ (PNG images),\n"
              "radar0/, state_groundtruth_estimate0/, Kalibr-style YAML calibration (README,\n"
              "'Datasets'). radvio replay runs the estimator on it without the simulator.");
  p.positional("SCENARIO.yaml", "the scenario file")
      .option("out", "DATASET", "the dataset folder to write")
      .option("seed", "N", "sensor-noise seed, replacing the scenario's seed")
      .option("png-compression", "LEVEL",
              "0 (default): images stored uncompressed in their PNGs, fastest replay; 1-12:\n"
              "deflated (libdeflate's levels), ~40 % smaller folder, ~1 ms more per frame");
  try {
    if (!p.parse(args)) return 0;
    if (!p.has("out")) throw UsageError("--out DATASET is required");
    sim::Scenario scenario = sim::loadScenario(p.positionals()[0]);
    if (scenario.faults.any()) {
      std::printf("note: the recording is the undamaged stream; dataset.yaml keeps the "
                  "scenario's faults:, which radvio replay applies (--no-faults: it does not)\n");
    }
    if (p.has("seed")) {
      scenario.seed = static_cast<uint64_t>(p.getInt("seed", 0, 9'000'000'000'000'000'000LL));
    }
    const std::string dir = p.get("out");
    constexpr int kMaxLevel = sim::DatasetWriter::kMaxPngCompressionLevel;
    const int png_level = p.has("png-compression")
                              ? static_cast<int>(p.getInt("png-compression", 0, kMaxLevel))
                              : sim::DatasetWriter::kDefaultPngCompressionLevel;
    // dataset.yaml needs the flight's length and duration: written again after the flight
    sim::DatasetWriter writer(dir, sim::DatasetInfo{}, sim::scenarioCalibration(scenario),
                              png_level);
    const sim::FlightRecord flight = sim::flyScenario(scenario, writer);
    for (const sim::GroundTruthState& g : flight.ground_truth) writer.addGroundTruth(g);
    writer.finish();
    sim::writeDatasetInfo(dir, sim::datasetInfo(scenario, flight));
    const double minutes = flight.duration_s / 60.0;
    std::printf("%s: %.1f s flown in %.1f s wall (%.2fx real time); %llu IMU samples, %llu images, "
                "%llu radar scans; %.1f MB (%.1f MB per minute of flight)\n",
                dir.c_str(), flight.duration_s, flight.wall_s, flight.realTimeFactor(),
                static_cast<unsigned long long>(flight.imu_samples),
                static_cast<unsigned long long>(flight.images),
                static_cast<unsigned long long>(flight.radar_scans), writer.bytesWritten() / 1e6,
                minutes > 0 ? writer.bytesWritten() / 1e6 / minutes : 0.0);
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "radvio record: " << e.what() << "\n\n" << p.help();
    return 2;
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "radvio record: " << e.what() << "\n";
    return 1;
  }
}

const CommandRegistration reg{"record", &runRecord};

}  // namespace
}  // namespace rvio::tools
