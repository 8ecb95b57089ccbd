// radvio sweep BASE.yaml --param PATH --values LIST: one scenario flown at every value of one
// parameter (rvio/sim/sweep.h), each variant in its own `radvio run` process (rvio/sim/run_jobs.h),
// then DIR/sweep.md, sweep.csv and sweep.png (tools/plot_sweep.py).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "args.h"
#include "command.h"
#include "run_common.h"
#include "rvio/config/yaml_config.h"
#include "rvio/eval/plots.h"
#include "rvio/sim/harness/run_jobs.h"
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

sim::SweepSpec specFrom(const ArgParser& p) {
  sim::SweepSpec spec;
  if (p.has("preset")) {
    spec = sim::sweepPreset(p.get("preset")).spec;
    spec.base_file = sourcePath(spec.base_file);
  }
  if (p.positionals().size() > 1) throw UsageError("give one base scenario file");
  if (!p.positionals().empty()) spec.base_file = p.positionals()[0];
  if (spec.base_file.empty()) throw UsageError("give a base scenario file or --preset NAME");
  if (!fs::is_regular_file(spec.base_file)) {
    throw UsageError("no such scenario file: " + spec.base_file);
  }
  if (p.has("param")) spec.parameter = p.get("param");
  if (spec.parameter.empty()) throw UsageError("--param PATH is required (or --preset NAME)");
  if (p.has("values")) spec.values = sim::splitSweepValues(p.get("values"));
  if (spec.values.empty()) throw UsageError("--values LIST is required (or --preset NAME)");
  if (p.has("set")) {
    for (const auto& kv : sim::splitSweepSettings(p.get("set"))) spec.fixed.push_back(kv);
  }
  if (p.has("duration")) spec.duration_s = p.getDouble("duration", 0.1, 86400.0);
  if (p.has("name")) spec.name = p.get("name");
  return spec;
}

int runSweep(const std::vector<std::string>& args) {
  ArgParser p("radvio sweep",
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
  p.positional("BASE.yaml", "the base scenario (default: the preset's)", -1, 0)
      .option("preset", "NAME", "a predefined sweep (see above)")
      .option("param", "PATH", "the key path to sweep, e.g. trajectory.speed_mps")
      .option("values", "LIST", "comma-separated values, in sweep order, e.g. 2,4,6")
      .option("set", "LIST", "comma-separated PATH=VALUE set in every variant")
      .option("duration", "S", "crop every flight to S seconds (duration_s of each variant)")
      .option("name", "NAME", "the sweep's name (variant names NAME_<value>)")
      .option("out", "DIR", "output folder (default runs/sweeps/<name>)")
      .option("jobs", "N", "variants flown at a time", "2")
      .option("configs", "LIST", "passed to radvio run", "rio,vio,radvio,rrxio")
      .option("seed", "N", "passed to radvio run")
      .flag("figures", "also draw each run's own figures (off: only sweep.png)");
  try {
    if (!p.parse(args)) return 0;
    const int jobs_at_once = static_cast<int>(p.getInt("jobs", 1, 64));
    const std::vector<std::string> configs = parseConfigurationList(p.get("configs"));
    const sim::SweepSpec spec = specFrom(p);
    const std::vector<sim::SweepVariant> variants = sim::makeSweepVariants(spec);
    const std::string out =
        p.has("out") ? p.get("out") : "runs/sweeps/" + sim::sweepName(spec);
    const fs::path scenarios = fs::path(out) / "scenarios", runs = fs::path(out) / "runs";
    fs::create_directories(scenarios);
    std::vector<sim::RunJob> jobs;
    for (const sim::SweepVariant& v : variants) {
      const std::string file = (scenarios / (v.name + ".yaml")).string();
      std::ofstream f(file);
      f << v.yaml;
      if (!f.flush()) throw std::runtime_error(file + ": cannot be written");
      jobs.push_back(sim::makeRunJob(file, (fs::path(out) / "logs").string()));
    }
    std::vector<std::string> run_args = {"--out", runs.string(), "--configs", p.get("configs")};
    if (p.has("seed")) run_args.insert(run_args.end(), {"--seed", p.get("seed")});
    if (!p.has("figures")) run_args.push_back("--no-figures");
    std::printf("sweep %s: %s = %zu values, %zu configurations, %d at a time -> %s\n",
                sim::sweepName(spec).c_str(), spec.parameter.c_str(), variants.size(),
                configs.size(), jobs_at_once, out.c_str());
    std::fflush(stdout);
    const double wall = sim::runJobs(jobs, sim::selfExecutable(), run_args, jobs_at_once);

    const auto points = sim::collectSweepPoints(variants, runs.string(), configs);
    const sim::SweepTable table = sim::writeSweepTable(spec, points, configs, out);
    const rvio::process::ProcessResult plot = rvio::process::runProcess(
        {eval::systemPython(), std::string(RVIO_SOURCE_DIR) + "/tools/plot_sweep.py", out,
         spec.parameter});
    if (plot.exit_code != 0) std::cerr << "sweep.png: " << plot.output;
    std::printf("\n%s\n", table.markdown.c_str());
    int without = 0;
    for (const sim::RunJob& j : jobs) {
      if (j.exit_code != 0) {
        ++without;
        std::printf("%s: radvio run exit %d, log %s\n", j.name.c_str(), j.exit_code,
                    j.log_file.c_str());
      }
    }
    std::printf("sweep: %zu runs in %.1f s wall, %d without results; %s/sweep.md, sweep.csv, "
                "sweep.png\n",
                jobs.size(), wall, without, out.c_str());
    return without ? 1 : 0;
  } catch (const UsageError& e) {
    std::cerr << "radvio sweep: " << e.what() << "\n\n" << p.help();
    return 2;
  } catch (const sim::SweepError& e) {
    std::cerr << "radvio sweep: " << e.what() << "\n";
    return 2;
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "radvio sweep: " << e.what() << "\n";
    return 1;
  }
}

const CommandRegistration reg{"sweep", &runSweep};

}  // namespace
}  // namespace rvio::tools
