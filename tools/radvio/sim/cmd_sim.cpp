// radvio sim: fly a scenario headless and write its run folder (see rvio/sim/sim_run.h).
#include <cstdio>
#include <memory>

#include "command.h"
#include "run_common.h"
#include "rvio/process/process.h"
#include "rvio/sim/harness/sim_run.h"

namespace rvio::tools {
namespace {

// The commit of the source tree, with "-dirty" for local changes; "unknown" without git.
std::string gitCommit() {
  try {
    const process::ProcessResult r = process::runProcess(
        {"git", "-C", RVIO_SOURCE_DIR, "describe", "--always", "--dirty", "--abbrev=40"});
    std::string s = r.output.substr(0, r.output.find('\n'));
    return r.exit_code == 0 && !s.empty() ? s : "unknown";
  } catch (const std::runtime_error&) {  // no git on this machine
    return "unknown";
  }
}

struct SimArgs {
  std::string scenario_file;
  std::string out = "runs";
  std::optional<uint64_t> seed;
  bool save_images = false, preview = false, force = false;
};

int runSim(const SimArgs& args) {
  sim::Scenario scenario = sim::loadScenario(args.scenario_file);
  if (args.seed) scenario.seed = *args.seed;
  sim::SimRunInfo info;
  info.git_commit = gitCommit();
  info.command_line = commandLine();
  sim::SimOutputs outputs;
  outputs.save_images = args.save_images;
  outputs.preview = args.preview;
  eval::OutputFolder folder = claimRunFolder(args.out, scenario.name, args.force);
  const sim::SimRunSummary r = sim::runSimToFolder(scenario, args.out, info, outputs);
  folder.complete();
  std::printf("%s: %.1f s flown in %.3f s wall (%.1fx real time), %llu IMU samples, "
              "%llu radar scans (%.1f points/scan), %llu camera frames, tracking RMS %.3f m\n",
              r.folder.c_str(), r.sim_duration_s, r.flight_wall_s, r.real_time_factor,
              static_cast<unsigned long long>(r.imu_samples),
              static_cast<unsigned long long>(r.radar_scans),
              r.radar_scans ? double(r.radar_points) / r.radar_scans : 0.0,
              static_cast<unsigned long long>(r.camera_frames), r.stats.rmsPositionError());
  return 0;
}

CommandRun defineSim(CLI::App& cmd) {
  auto args = std::make_shared<SimArgs>();
  cmd.footer("Fly a scenario headless: MuJoCo physics, controller, IMU and radar on one clock.\n"
             "Writes DIR/<scenario name>/ with groundtruth.tum, groundtruth.csv, imu.csv,\n"
             "imu_bias.csv, radar.csv, radar.yaml, config.yaml (the effective scenario) and\n"
             "manifest.json.");
  addScenarioArgument(cmd, args->scenario_file, "the scenario file (e.g. scenarios/default.yaml)");
  cmd.add_option("--out", args->out, "folder for the run folder")
      ->type_name("DIR")
      ->capture_default_str();
  addSeedOption(cmd, args->seed);
  addForceOption(cmd, args->force);
  cmd.add_flag("--save-images", args->save_images,
               "render the camera; write cam0/<t_ns>.png, cam0.csv and camchain.yaml");
  cmd.add_flag("--preview", args->preview,
               "render the camera; write preview.png, a contact sheet of the run");
  return [args] { return runSim(*args); };
}

const CommandRegistration reg{"sim", &defineSim};

}  // namespace
}  // namespace rvio::tools
