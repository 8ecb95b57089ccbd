// radvio run SCENARIO.yaml: fly the scenario once, feed the one sensor stream to every estimator
// configuration (render once, estimate N times), write the run folder DIR/<scenario>/.
#include <fstream>
#include <iostream>
#include <memory>

#include "command.h"
#include "run_common.h"
#include "rvio/sim/harness/expected_outcome.h"
#include "rvio/sim/stream/faults.h"
#include "rvio/sim/harness/live_run.h"

namespace rvio::tools {
namespace {

// "sim_s total_s wall_s", rewritten in place (radvio suite polls it).
void writeProgress(const std::string& path, const sim::FlightProgress& p) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << p.sim_s << " " << p.total_s << " " << p.wall_s << "\n";
  }
  std::rename(tmp.c_str(), path.c_str());
}

struct RunArgs {
  std::string scenario_file;
  std::string out = "runs";
  std::string configs = "rio,vio,radvio,rrxio";
  std::optional<uint64_t> seed;
  std::optional<std::string> progress_file;
  bool no_figures = false, save_features = false, check = false, force = false;
  EstimatorArgs estimator;
};

int runRun(const RunArgs& args) {
  const auto configs = configurationList(args.configs);
  if (args.progress_file) {  // found now, not as a silent gap in a suite's display
    std::ofstream probe(*args.progress_file + ".tmp");
    if (!probe) {
      throw std::runtime_error("--progress " + *args.progress_file + ": cannot be written (" +
                               *args.progress_file + ".tmp cannot be created)");
    }
    probe.close();
    std::remove((*args.progress_file + ".tmp").c_str());
  }
  sim::Scenario scenario = sim::loadScenario(args.scenario_file);
  if (args.seed) scenario.seed = *args.seed;
  scenario.estimator = estimatorSettings(args.estimator, scenario.estimator);
  sim::RunPipeline pipeline(configs, sim::scenarioCalibration(scenario), scenario.estimator);
  // refused before the flight, not after it
  eval::OutputFolder folder = claimRunFolder(args.out, scenario.name, args.force);
  if (args.save_features) pipeline.saveFeatureImages(folder.path());
  sim::FaultInjector faults(scenario.faults, scenario.seed, pipeline);
  const sim::FlightRecord flight =
      sim::flyScenario(scenario, faults, [&](const sim::FlightProgress& fp) {
        if (args.progress_file) writeProgress(*args.progress_file, fp);
      });
  faults.finish();
  const sim::DatasetInfo info = sim::datasetInfo(scenario, flight);
  eval::RunOutput run = sim::runOutput(scenario.name, info, flight.calibration,
                                       flight.ground_truth, flight.realTimeFactor());
  run.faults = faults.counts();
  if (scenario.faults.any()) printFaultReport(faults.counts());
  const eval::RunMetrics m = finishRun(folder.path(), run, pipeline, !args.no_figures);
  folder.complete();
  std::printf("  flight: %.1f s in %.1f s wall, %llu IMU samples, %llu images, %llu radar scans\n",
              flight.duration_s, flight.wall_s,
              static_cast<unsigned long long>(flight.imu_samples),
              static_cast<unsigned long long>(flight.images),
              static_cast<unsigned long long>(flight.radar_scans));
  const auto problems = sim::checkExpectedOutcome(scenario.expected, m);
  for (const std::string& v : problems) std::printf("  expected outcome not met: %s\n", v.c_str());
  return args.check && !problems.empty() ? 3 : 0;
}

CommandRun defineRun(CLI::App& cmd) {
  auto args = std::make_shared<RunArgs>();
  cmd.footer(
      "Fly a scenario (physics, controller, IMU, camera, radar on one clock) and feed the\n"
      "same sensor stream to every estimator configuration. Writes DIR/<scenario>/:\n"
      "groundtruth.tum (at groundtruth_rate_hz), <config>.tum (poses at the estimator's\n"
      "output stamps), groundtruth_at_stamps/<config>.tum (ground truth interpolated at\n"
      "exactly those stamps, what the metrics compare against),\n"
      "metrics.json (status, APE, RPE@10 m, drift, ms per image / radar scan, length,\n"
      "duration, real-time factor), <config>_updates.csv, <config>_extrinsics.csv,\n"
      "extrinsics_truth.csv and figures/. A configuration that throws is a failed result.");
  addScenarioArgument(cmd, args->scenario_file, "the scenario file (e.g. scenarios/forest1.yaml)");
  cmd.add_option("--out", args->out, "folder for the run folder")
      ->type_name("DIR")
      ->capture_default_str();
  addConfigurationsOption(cmd, args->configs,
                          "comma-separated configurations (rio, vio, radvio, rrxio, imu)");
  addSeedOption(cmd, args->seed);
  cmd.add_option("--progress", args->progress_file,
                 "rewrite FILE with 'sim_s total_s wall_s' every simulated second")
      ->type_name("FILE");
  cmd.add_flag("--no-figures", args->no_figures, "skip the matplotlib figures");
  cmd.add_flag("--save-features", args->save_features,
               "write each image with the tracked features drawn on it (PNG) into\n"
               "DIR/<name>/features/<config>/");
  addForceOption(cmd, args->force);
  cmd.add_flag("--check", args->check, "exit 3 if the scenario's expected outcome is not met");
  addEstimatorOptions(cmd, args->estimator);
  return [args] { return runRun(*args); };
}

const CommandRegistration reg{"run", &defineRun};

}  // namespace
}  // namespace rvio::tools
