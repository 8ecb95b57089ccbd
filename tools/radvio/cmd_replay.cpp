// radvio replay DATASET: the unchanged estimator on a recording, writing the run folder of
// `radvio run` (TUM files, metrics against the dataset's ground truth when it has one, figures).
#include <chrono>
#include <iostream>
#include <memory>

#include "command.h"
#include "option_checks.h"
#include "replay_bag.h"
#include "run_common.h"
#include "rvio/sim/stream/dataset.h"

namespace rvio::tools {
namespace {

struct ReplayArgs {
  std::string dataset;
  std::string out = "runs";
  std::string configs = "rio,vio,radvio,rrxio";
  std::optional<std::string> name, bag_config;
  std::optional<int> jobs;
  bool save_features = false, no_figures = false, no_faults = false, force = false;
  EstimatorArgs estimator;
};

// A recording: sim::DatasetReader, or ros1::BagReader (the same interface). `open` reads it.
template <typename Open>
int replayRecording(const ReplayArgs& args, Open&& open) {
  try {
    const auto configs = configurationList(args.configs);
    // a bad --estimator-config file is found before the dataset is read
    sim::EstimatorSettings settings = estimatorSettings(args.estimator);
    const int jobs = args.jobs.value_or(static_cast<int>(configs.size()));
    const auto t0 = std::chrono::steady_clock::now();
    const auto recording = open();
    const auto& dataset = *recording;
    if (dataset.calibration().radar && !dataset.calibration().radar->doppler_noise_std_mps) {
      std::cerr << "radvio replay: radar0/radar.yaml states no doppler_noise_std_mps: the Doppler "
                   "noise variance is the estimator's default, "
                << estimator::radar::DopplerUpdateConfig().noise_variance
                << " m²/s², unless --estimator-config sets radar.doppler.noise_variance\n";
    }
    // the recording's prior (its scenario's), unless the command line gives one
    settings = estimatorSettings(args.estimator, dataset.info().estimator);
    const std::string name = args.name.value_or(dataset.info().name);
    if (const std::string problem = eval::folderNameProblem(name); !problem.empty()) {
      throw std::runtime_error(args.name ? "--name " + problem
                                         : args.dataset + "/dataset.yaml: name " + problem +
                                               " (--name NAME gives another)");
    }
    sim::RunPipeline pipeline(configs, dataset.calibration(), settings, jobs);
    // refused before estimating, not after it
    eval::OutputFolder folder = claimRunFolder(args.out, name, args.force);
    if (args.save_features) pipeline.saveFeatureImages(folder.path());
    // the recorded scenario's faults, damaging the stream as in its live run
    const sim::FaultSettings no_faults;
    const sim::FaultSettings& recorded = args.no_faults ? no_faults : dataset.info().faults;
    sim::FaultInjector faults(recorded, dataset.info().seed, pipeline);
    dataset.play(faults);
    faults.finish();
    pipeline.finish();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    eval::RunOutput run;
    run.scenario = name;
    run.ground_truth = sim::groundTruthTrajectory(dataset.groundTruth());
    if (run.ground_truth.empty()) {
      std::cerr << "radvio replay: " << args.dataset
                << " has no ground truth (a dataset's state_groundtruth_estimate0/data.csv, a "
                   "bag's pose topic): the estimates are written "
                   "without metrics\n";
    }
    run.length_m = dataset.info().length_m;
    run.duration_s = dataset.info().duration_s;
    if (run.duration_s && wall_s > 0) run.real_time_factor = *run.duration_s / wall_s;
    run.drift_variant = dataset.info().drift_variant;
    run.overlap_only = true;  // a recording's ground truth rarely covers all of it
    run.faults = faults.counts();
    if (recorded.any()) printFaultReport(faults.counts());
    if (dataset.calibration().radar) {
      eval::ExtrinsicRecord truth;
      truth.p_BR_B = dataset.calibration().T_BR.p_BS_B;
      truth.q_BR = dataset.calibration().T_BR.q_BS;
      run.radar_extrinsic_truth = truth;
    }
    if (run.ground_truth.empty()) {
      for (const auto& o : pipeline.outputs()) {
        eval::writeTum(folder.path() + "/" + o.name + ".tum", o.estimate);
      }
      folder.complete();
      return 0;
    }
    finishRun(folder.path(), run, pipeline, !args.no_figures);
    folder.complete();
    std::printf("  replay: %.3f s wall for %zu IMU samples, %zu images, %zu radar scans\n", wall_s,
                dataset.imuSamples(), dataset.images(), dataset.radarScans());
    return 0;
  } catch (const sim::DatasetError& e) {
    throw std::runtime_error(std::string("bad dataset: ") + e.what());
  }
}

int runReplay(const ReplayArgs& args) {
  if (std::filesystem::path(args.dataset).extension() == ".bag") {
    return replayBag(args.dataset, args.bag_config, [&](auto open) {
      return replayRecording(args, open);
    });
  }
  if (args.bag_config) throw UsageError("--bag-config: only for a BAG.bag, not a dataset folder");
  return replayRecording(args, [&] { return std::make_unique<sim::DatasetReader>(args.dataset); });
}

CommandRun defineReplay(CLI::App& cmd) {
  auto args = std::make_shared<ReplayArgs>();
  cmd.footer("Run estimator configurations on a dataset folder (EuRoC/ASL layout, see\n"
             "docs/datasets.md; written by radvio record or by you). Writes DIR/<name>/ as radvio run\n"
             "does; for a recording of a run, with the same seed, the estimates are\n"
             "byte-identical.");
  // not checked while parsing: the dataset reader names what is missing (an input error, exit 1)
  cmd.add_option("DATASET", args->dataset, "the dataset folder, or a ROS 1 BAG.bag (docs/ros.md)")
      ->required()
      ->type_name("");
  cmd.add_option("--bag-config", args->bag_config,
                 "for a BAG.bag: its topics, point fields, frames and calibration\n"
                 "files, or preset: radvio (default, what record --format rosbag\n"
                 "writes), radvio-released, irs, brio, ti-mmwave (docs/ros.md)")
      ->type_name("MAP.yaml");
  cmd.add_option("--out", args->out, "folder for the run folder")
      ->type_name("DIR")
      ->capture_default_str();
  addConfigurationsOption(cmd, args->configs);
  cmd.add_option("--name", args->name, "run folder name (default: the dataset's name)")
      ->type_name("NAME");
  cmd.add_option("--jobs", args->jobs,
                 "estimator threads: configurations spread over N threads while\n"
                 "the main thread reads and decodes the dataset; 0 = all on the\n"
                 "main thread (as radvio run). Same estimates for every N\n"
                 "(default: one thread per configuration)")
      ->type_name("N")
      ->check(integerIn(0, 64));
  cmd.add_flag("--save-features", args->save_features,
               "write each image with the tracked features drawn on it (PNG) into\n"
               "DIR/<name>/features/<config>/");
  cmd.add_flag("--no-figures", args->no_figures, "skip the matplotlib figures");
  addForceOption(cmd, args->force);
  cmd.add_flag("--no-faults", args->no_faults,
               "ignore the recorded scenario's faults: (dataset.yaml) and replay\n"
               "the undamaged stream");
  addEstimatorOptions(cmd, args->estimator);
  return [args] { return runReplay(*args); };
}

const CommandRegistration reg{"replay", &defineReplay};

}  // namespace
}  // namespace rvio::tools
