// radvio sweep BASE.yaml --param PATH --values LIST: one scenario flown at every value of one
// parameter (rvio/sim/harness/sweep.h), a campaign (rvio/sim/harness/campaign.h): each variant
// (x seed with --seeds) in its own `radvio run` process, resumable, then DIR/sweep.md, sweep.csv
// and sweep.png (tools/plot_sweep.py).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "campaign_options.h"
#include "command.h"
#include "option_checks.h"
#include "run_common.h"
#include "rvio/eval/plots.h"
#include "rvio/process/process.h"
#include "rvio/sim/harness/campaign.h"
#include "rvio/sim/harness/sweep.h"

namespace rvio::tools {
namespace {

namespace fs = std::filesystem;

std::string presetList() {
  std::string out;
  for (const sim::SweepPreset& p : sim::sweepPresets()) {
    out += "  " + p.name + ": " + p.description + "\n    " + p.spec.base_file + " " +
           p.spec.parameter + " =";
    for (const std::string& v : p.spec.values) out += " " + v;
    for (const auto& [k, v] : p.spec.fixed) out += ", " + k + "=" + v;
    out += "\n";
  }
  return out;
}

// A preset's base is relative to the source tree; keep a path that exists as it is.
std::string sourcePath(const std::string& path) {
  if (fs::exists(path) || fs::path(path).is_absolute()) return path;
  return (fs::path(RVIO_SOURCE_DIR) / path).string();
}

struct SweepArgs {
  std::optional<std::string> base_file, preset, param, values, set, name, out;
  std::optional<double> duration_s;
  int jobs = 2;
  std::string configs = "rio,vio,radvio,rrxio";
  std::optional<uint64_t> seed, seeds, seed_base;
  bool figures = false, force = false;
};

std::vector<std::string> presetNames() {
  std::vector<std::string> names;
  for (const sim::SweepPreset& p : sim::sweepPresets()) names.push_back(p.name);
  return names;
}

// The preset's spec (if any) with the command line's options over it.
sim::SweepSpec specFrom(const SweepArgs& args) {
  sim::SweepSpec spec;
  if (args.preset) {
    spec = sim::sweepPreset(*args.preset).spec;
    spec.base_file = sourcePath(spec.base_file);
  }
  if (args.base_file) spec.base_file = *args.base_file;
  if (spec.base_file.empty()) throw UsageError("give a base scenario file or --preset NAME");
  if (args.param) spec.parameter = *args.param;
  if (spec.parameter.empty()) throw UsageError("--param PATH is required (or --preset NAME)");
  if (args.values) spec.values = sim::splitSweepValues(*args.values);
  if (spec.values.empty()) throw UsageError("--values LIST is required (or --preset NAME)");
  if (args.set) {
    for (const auto& kv : sim::splitSweepSettings(*args.set)) spec.fixed.push_back(kv);
  }
  if (args.duration_s) spec.duration_s = args.duration_s;
  if (args.name) spec.name = *args.name;
  return spec;
}

int runSweep(const SweepArgs& args) {
  const std::vector<std::string> configs = configurationList(args.configs);
  sim::SweepSpec spec;
  std::vector<sim::SweepVariant> variants;
  try {  // a bad path or value is a usage error, found before anything flies
    spec = specFrom(args);
    variants = sim::makeSweepVariants(spec);
  } catch (const sim::SweepError& e) {
    throw UsageError(e.what());
  }
  const std::string out = args.out.value_or("runs/sweeps/" + sim::sweepName(spec));
  sim::CampaignSpec campaign;
  campaign.name = sim::sweepName(spec);
  campaign.scenario_files = {spec.base_file};
  campaign.configurations = configs;
  campaign.seed = args.seed;
  campaign.sweep = sim::CampaignSweep{spec.parameter, spec.values, spec.fixed, campaign.name};
  campaign.duration_s = spec.duration_s;
  campaign.out = out;
  applySeedOptions(campaign, args.seeds, args.seed_base);
  const sim::CampaignPlan plan = sim::planCampaign(campaign);
  sim::CampaignRunOptions options;
  options.run_args = {"--configs", args.configs};
  if (!args.figures) options.run_args.push_back("--no-figures");
  options.jobs_at_once = args.jobs;
  options.force = args.force;
  std::printf("sweep %s: %s = %zu values%s, %zu configurations, %d at a time -> %s\n",
              campaign.name.c_str(), spec.parameter.c_str(), variants.size(),
              campaign.seeds ? (" x " + std::to_string(*campaign.seeds) + " seeds").c_str() : "",
              configs.size(), args.jobs, out.c_str());
  std::fflush(stdout);
  const sim::CampaignOutcome outcome =
      sim::flyCampaign(plan, process::selfExecutable("radvio"), options);
  if (outcome.interrupted) return 130;

  // each seed's points, then their means per value (one seed: the points themselves)
  const std::string runs = (fs::path(out) / "runs").string();
  std::vector<std::vector<sim::SweepPoint>> per_seed;
  for (uint64_t i = 0; i < campaign.seeds.value_or(1); ++i) {
    std::vector<sim::SweepVariant> seeded = variants;
    if (campaign.seeds) {
      for (sim::SweepVariant& v : seeded) v.name += "_s" + std::to_string(campaign.seed_base + i);
    }
    per_seed.push_back(sim::collectSweepPoints(seeded, runs, configs));
  }
  const auto points = sim::meanOverSeeds(per_seed);
  const sim::SweepTable table = sim::writeSweepTable(spec, points, configs, out);
  const rvio::process::ProcessResult plot = rvio::process::runProcess(
      {eval::systemPython(), std::string(RVIO_SOURCE_DIR) + "/tools/plot_sweep.py", out,
       spec.parameter});
  if (plot.exit_code != 0) std::cerr << "sweep.png: " << plot.output;
  std::printf("\n%s\n", table.markdown.c_str());
  if (campaign.seeds) mergeCampaignRuns(plan);  // the statistics over the seeds
  std::printf("sweep: %zu runs, %d without results; %s/sweep.md, sweep.csv, sweep.png\n",
              plan.runs.size(), outcome.failed, out.c_str());
  return outcome.failed ? 1 : 0;
}

CommandRun defineSweep(CLI::App& cmd) {
  auto args = std::make_shared<SweepArgs>();
  cmd.footer(
      "Fly a scenario at every value of one parameter (a dotted key path of the scenario\n"
      "file) and score every configuration at each: the variants (validated like any\n"
      "scenario) in DIR/scenarios/, their runs in DIR/runs/ (radvio run each, --jobs at a\n"
      "time, logs in DIR/logs/), then DIR/sweep.md, DIR/sweep.csv (value x configuration:\n"
      "status, APE, RPE, drift, radar points and Doppler inliers per scan) and\n"
      "DIR/sweep.png (APE against the parameter, x for failures; Doppler inliers).\n"
      "Example: radvio sweep scenarios/field1.yaml --param trajectory.speed_mps\n"
      "         --values 2,4,6,8,10,12 --duration 30 --out runs/sweeps/speed\n"
      "Predefined sweeps (--preset NAME; --param/--values/--set/--duration override):\n" +
      presetList());
  cmd.add_option("BASE.yaml", args->base_file, "the base scenario (default: the preset's)")
      ->check(CLI::ExistingFile.description(""))
      ->type_name("");
  cmd.add_option("--preset", args->preset, "a predefined sweep (listed below)")
      ->type_name("NAME")
      ->check(oneOf(presetNames(), "sweep"));
  cmd.add_option("--param", args->param, "the key path to sweep, e.g. trajectory.speed_mps")
      ->type_name("PATH");
  cmd.add_option("--values", args->values, "comma-separated values, in sweep order, e.g. 2,4,6")
      ->type_name("LIST");
  cmd.add_option("--set", args->set, "comma-separated PATH=VALUE set in every variant")
      ->type_name("LIST");
  cmd.add_option("--duration", args->duration_s,
                 "crop every flight to S seconds (duration_s of each variant)")
      ->type_name("S")
      ->check(numberIn(0.1, 86400.0));
  cmd.add_option("--name", args->name, "the sweep's name (variant names NAME_<value>)")
      ->type_name("NAME");
  cmd.add_option("--out", args->out, "output folder (default runs/sweeps/<name>)")
      ->type_name("DIR");
  cmd.add_option("--jobs", args->jobs, "variants flown at a time")
      ->type_name("N")
      ->check(integerIn(1, 64))
      ->capture_default_str();
  addConfigurationsOption(cmd, args->configs, "passed to radvio run");
  addSeedOption(cmd, args->seed, "sensor-noise seed, replacing the scenario's");
  addMonteCarloOptions(cmd, args->seeds, args->seed_base,
                       "the table shows the means over the seeds");
  cmd.add_flag("--force", args->force, "re-fly variants whose run folder is complete");
  cmd.add_flag("--figures", args->figures, "also draw each run's own figures (off: only sweep.png)");
  return [args] { return runSweep(*args); };
}

const CommandRegistration reg{"sweep", &defineSweep};

}  // namespace
}  // namespace rvio::tools
