// radvio replay DATASET: the unchanged estimator on a recording, writing the run folder of
// `radvio run` (TUM files, metrics against the dataset's ground truth when it has one, figures).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "args.h"
#include "command.h"
#include "run_common.h"
#include "rvio/config/yaml_config.h"
#include "rvio/sim/stream/dataset.h"

namespace rvio::tools {
namespace {

int runReplay(const std::vector<std::string>& args) {
  ArgParser p("radvio replay",
              "Run estimator configurations on a dataset folder (EuRoC/ASL layout, see README\n"
              "'Datasets'; written by radvio record or by you). Writes DIR/<name>/ as radvio run\n"
              "does; for a recording of a run, with the same seed, the estimates are byte-identical.");
  p.positional("DATASET", "the dataset folder")
      .option("out", "DIR", "folder for the run folder", "runs")
      .option("configs", "LIST", "comma-separated configurations", "rio,vio,radvio,rrxio")
      .option("name", "NAME", "run folder name (default: the dataset's name)")
      .option("jobs", "N",
              "estimator threads: configurations spread over N threads while the main thread\n"
              "reads and decodes the dataset; 0 = all on the main thread (as radvio run).\n"
              "Same estimates for every N (default: one thread per configuration)")
      .flag("save-features", "write each image with the tracked features drawn on it (PNG) "
                             "into DIR/<name>/features/<config>/")
      .flag("no-figures", "skip the matplotlib figures")
      .flag("no-faults", "ignore the recorded scenario's faults: (dataset.yaml) and replay the "
                         "undamaged stream");
  addEstimatorOptions(p);
  try {
    if (!p.parse(args)) return 0;
    const auto configs = parseConfigurationList(p.get("configs"));
    sim::EstimatorSettings settings = estimatorSettings(p);  // options checked before reading
    const int jobs = p.has("jobs") ? static_cast<int>(p.getInt("jobs", 0, 64))
                                   : static_cast<int>(configs.size());
    const auto t0 = std::chrono::steady_clock::now();
    const sim::DatasetReader dataset(p.positionals()[0]);
    if (dataset.calibration().radar && !dataset.calibration().radar->doppler_noise_std_mps) {
      std::cerr << "radvio replay: radar0/radar.yaml states no doppler_noise_std_mps: the Doppler "
                   "noise variance is the estimator's default, "
                << estimator::radar::DopplerUpdateConfig().noise_variance
                << " m²/s², unless --estimator-config sets radar.doppler.noise_variance\n";
    }
    // the recording's prior (its scenario's), unless the command line gives one
    settings = estimatorSettings(p, dataset.info().estimator);
    sim::RunPipeline pipeline(configs, dataset.calibration(), settings, jobs);
    const std::string name = p.has("name") ? p.get("name") : dataset.info().name;
    if (p.has("save-features")) pipeline.saveFeatureImages(p.get("out") + "/" + name);
    // the recorded scenario's faults, damaging the stream as in its live run
    const sim::FaultSettings no_faults;
    const sim::FaultSettings& recorded = p.has("no-faults") ? no_faults : dataset.info().faults;
    sim::FaultInjector faults(recorded, dataset.info().seed, pipeline);
    dataset.play(faults);
    faults.finish();
    pipeline.finish();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    eval::RunOutput run;
    run.scenario = name;
    run.ground_truth = sim::groundTruthTrajectory(dataset.groundTruth());
    if (run.ground_truth.empty()) {
      std::cerr << "radvio replay: " << p.positionals()[0]
                << " has no state_groundtruth_estimate0/data.csv: the estimates are written "
                   "without metrics\n";
    }
    run.length_m = dataset.info().length_m;
    run.duration_s = dataset.info().duration_s;
    if (run.duration_s && wall_s > 0) run.real_time_factor = *run.duration_s / wall_s;
    run.drift_variant = dataset.info().drift_variant;
    run.faults = faults.counts();
    if (recorded.any()) printFaultReport(faults.counts());
    if (dataset.calibration().radar) {
      eval::ExtrinsicRecord truth;
      truth.p_BR_B = dataset.calibration().T_BR.p_BS_B;
      truth.q_BR = dataset.calibration().T_BR.q_BS;
      run.radar_extrinsic_truth = truth;
    }
    if (run.ground_truth.empty()) {
      std::filesystem::create_directories(p.get("out") + "/" + run.scenario);
      for (const auto& o : pipeline.outputs()) {
        eval::writeTum(p.get("out") + "/" + run.scenario + "/" + o.name + ".tum", o.estimate);
      }
      return 0;
    }
    finishRun(p.get("out") + "/" + run.scenario, run, pipeline, !p.has("no-figures"));
    std::printf("  replay: %.3f s wall for %zu IMU samples, %zu images, %zu radar scans\n", wall_s,
                dataset.imuSamples(), dataset.images(), dataset.radarScans());
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "radvio replay: " << e.what() << "\n\n" << p.help();
    return 2;
  } catch (const sim::DatasetError& e) {
    std::cerr << "radvio replay: bad dataset: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "radvio replay: " << e.what() << "\n";
    return 1;
  }
}

const CommandRegistration reg{"replay", &runReplay};

}  // namespace
}  // namespace rvio::tools
