// radvio run SCENARIO.yaml: fly the scenario once, feed the one sensor stream to every estimator
// configuration (render once, estimate N times), write the run folder DIR/<scenario>/.
#include <fstream>
#include <iostream>

#include "args.h"
#include "command.h"
#include "run_common.h"
#include "rvio/config/yaml_config.h"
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

int runRun(const std::vector<std::string>& args) {
  ArgParser p("radvio run",
              "Fly a scenario (physics, controller, IMU, camera, radar on one clock) and feed the\n"
              "same sensor stream to every estimator configuration. Writes DIR/<scenario>/:\n"
              "groundtruth.tum (at groundtruth_rate_hz), <config>.tum (poses at the estimator's\n"
              "output stamps), groundtruth_at_stamps/<config>.tum (ground truth interpolated at\n"
              "exactly those stamps, what the metrics compare against),\n"
              "metrics.json (status, APE, RPE@10 m, drift, ms per image / radar scan, length,\n"
              "duration, real-time factor), <config>_updates.csv, <config>_extrinsics.csv,\n"
              "extrinsics_truth.csv and figures/. A configuration that throws is a failed result.");
  p.positional("SCENARIO.yaml", "the scenario file (e.g. scenarios/forest1.yaml)")
      .option("out", "DIR", "folder for the run folder", "runs")
      .option("configs", "LIST", "comma-separated configurations (rio, vio, radvio, rrxio, imu)",
              "rio,vio,radvio,rrxio")
      .option("seed", "N", "sensor-noise seed, replacing the scenario's seed")
      .option("progress", "FILE", "rewrite FILE with 'sim_s total_s wall_s' every simulated second")
      .flag("no-figures", "skip the matplotlib figures")
      .flag("save-features", "write each image with the tracked features drawn on it (PNG) "
                             "into DIR/<name>/features/<config>/")
      .flag("check", "exit 3 if the scenario's expected outcome is not met");
  addEstimatorOptions(p);
  try {
    if (!p.parse(args)) return 0;
    const auto configs = parseConfigurationList(p.get("configs"));
    sim::Scenario scenario = sim::loadScenario(p.positionals()[0]);
    if (p.has("seed")) {
      scenario.seed = static_cast<uint64_t>(p.getInt("seed", 0, 9'000'000'000'000'000'000LL));
    }
    scenario.estimator = estimatorSettings(p, scenario.estimator);
    sim::RunPipeline pipeline(configs, sim::scenarioCalibration(scenario), scenario.estimator);
    if (p.has("save-features")) pipeline.saveFeatureImages(p.get("out") + "/" + scenario.name);
    sim::FaultInjector faults(scenario.faults, scenario.seed, pipeline);
    const std::string progress_file = p.has("progress") ? p.get("progress") : "";
    const sim::FlightRecord flight =
        sim::flyScenario(scenario, faults, [&](const sim::FlightProgress& fp) {
          if (!progress_file.empty()) writeProgress(progress_file, fp);
        });
    faults.finish();
    const sim::DatasetInfo info = sim::datasetInfo(scenario, flight);
    eval::RunOutput run = sim::runOutput(scenario.name, info, flight.calibration,
                                         flight.ground_truth, flight.realTimeFactor());
    run.faults = faults.counts();
    if (scenario.faults.any()) printFaultReport(faults.counts());
    const eval::RunMetrics m =
        finishRun(p.get("out") + "/" + scenario.name, run, pipeline, !p.has("no-figures"));
    std::printf("  flight: %.1f s in %.1f s wall, %llu IMU samples, %llu images, %llu radar scans\n",
                flight.duration_s, flight.wall_s,
                static_cast<unsigned long long>(flight.imu_samples),
                static_cast<unsigned long long>(flight.images),
                static_cast<unsigned long long>(flight.radar_scans));
    const auto problems = sim::checkExpectedOutcome(scenario.expected, m);
    for (const std::string& v : problems) std::printf("  expected outcome not met: %s\n", v.c_str());
    return p.has("check") && !problems.empty() ? 3 : 0;
  } catch (const UsageError& e) {
    std::cerr << "radvio run: " << e.what() << "\n\n" << p.help();
    return 2;
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "radvio run: " << e.what() << "\n";
    return 1;
  }
}

const CommandRegistration reg{"run", &runRun};

}  // namespace
}  // namespace rvio::tools
