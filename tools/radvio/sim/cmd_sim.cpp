// radvio sim: fly a scenario headless and write its run folder (see rvio/sim/sim_run.h).
#include <cstdio>
#include <iostream>

#include "args.h"
#include "command.h"
#include "rvio/config/yaml_config.h"
#include "rvio/sim/harness/sim_run.h"

namespace rvio::tools {
namespace {

// The commit of the source tree, with "-dirty" for local changes; "unknown" without git.
std::string gitCommit() {
  const std::string cmd =
      "git -C \"" RVIO_SOURCE_DIR "\" describe --always --dirty --abbrev=40 2>/dev/null";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "unknown";
  char buf[128] = "";
  const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
  pclose(p);
  std::string s = got ? buf : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

int runSim(const std::vector<std::string>& args) {
  ArgParser p("radvio sim",
              "Fly a scenario headless: MuJoCo physics, controller, IMU and radar on one clock.\n"
              "Writes DIR/<scenario name>/ with groundtruth.tum, groundtruth.csv, imu.csv,\n"
              "imu_bias.csv, radar.csv, radar.yaml, config.yaml (the effective scenario) and\n"
              "manifest.json.");
  p.positional("SCENARIO.yaml", "the scenario file (e.g. scenarios/default.yaml)")
      .option("out", "DIR", "folder for the run folder", "runs")
      .option("seed", "N", "sensor-noise seed, replacing the scenario's seed")
      .flag("save-images", "render the camera; write cam0/<t_ns>.png, cam0.csv and camchain.yaml")
      .flag("preview", "render the camera; write preview.png, a contact sheet of the run");
  try {
    if (!p.parse(args)) return 0;
    const std::string path = p.positionals()[0];
    sim::Scenario scenario = sim::loadScenario(path);
    if (p.has("seed")) {
      scenario.seed = static_cast<uint64_t>(p.getInt("seed", 0, 9'000'000'000'000'000'000LL));
    }
    sim::SimRunInfo info;
    info.git_commit = gitCommit();
    info.command_line = "radvio sim";
    for (const auto& a : args) info.command_line += " " + a;
    sim::SimOutputs outputs;
    outputs.save_images = p.has("save-images");
    outputs.preview = p.has("preview");
    const sim::SimRunSummary r = sim::runSimToFolder(scenario, p.get("out"), info, outputs);
    std::printf("%s: %.1f s flown in %.3f s wall (%.1fx real time), %llu IMU samples, "
                "%llu radar scans (%.1f points/scan), %llu camera frames, tracking RMS %.3f m\n",
                r.folder.c_str(), r.sim_duration_s, r.flight_wall_s, r.real_time_factor,
                static_cast<unsigned long long>(r.imu_samples),
                static_cast<unsigned long long>(r.radar_scans),
                r.radar_scans ? double(r.radar_points) / r.radar_scans : 0.0,
                static_cast<unsigned long long>(r.camera_frames), r.stats.rmsPositionError());
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "radvio sim: " << e.what() << "\n\n" << p.help();
    return 2;
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}

const CommandRegistration reg{"sim", &runSim};

}  // namespace
}  // namespace rvio::tools
