#include "run_common.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "option_checks.h"
#include "rvio/estimator/odometry_overrides.h"
#include "rvio/eval/plots.h"

namespace rvio::tools {
namespace {

std::vector<std::string> splitAtCommas(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    out.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

// "" if `list` names known configurations, each once; else what is wrong.
std::string configurationListProblem(const std::string& list) {
  const auto& known = sim::knownConfigurationNames();
  std::vector<std::string> seen;
  for (const std::string& name : splitAtCommas(list)) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      return "unknown configuration '" + name + "' (allowed: " + joinNames(known) + ")";
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      return "'" + name + "' given twice";
    }
    seen.push_back(name);
  }
  return "";
}

// X,Y,Z degrees, or nullopt.
std::optional<Eigen::Vector3d> parseRotationVector(const std::string& text) {
  Eigen::Vector3d v;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v.x(), &v.y(), &v.z(), &tail) != 3) {
    return std::nullopt;
  }
  return v;
}

std::string rotationPriorProblem(const std::string& text) {
  const auto v = parseRotationVector(text);
  if (!v) return "expected X,Y,Z (three numbers), got '" + text + "'";
  const std::string problem = sim::checkRotationPriorError(*v);
  return problem.empty() ? "" : "must be " + problem + ", got '" + text + "'";
}

}  // namespace

void addScenarioArgument(CLI::App& cmd, std::string& file, const std::string& help) {
  cmd.add_option("SCENARIO.yaml", file, help)->required()->type_name("");
}

void addSeedOption(CLI::App& cmd, std::optional<uint64_t>& seed, const std::string& help) {
  cmd.add_option("--seed", seed, help)->type_name("N")->check(integerIn(0, 9'000'000'000'000'000'000LL));
}

CLI::Option* addConfigurationsOption(CLI::App& cmd, std::string& list, const std::string& help) {
  return cmd.add_option("--configs", list, help)
      ->type_name("LIST")
      ->capture_default_str()
      ->check(CLI::Validator(configurationListProblem, ""));
}

std::vector<std::string> configurationList(const std::string& list) { return splitAtCommas(list); }

void addEstimatorOptions(CLI::App& cmd, EstimatorArgs& args) {
  cmd.add_option("--radar-prior-error-deg", args.radar_prior_error_deg,
                 "perturb every estimator's radar rotation prior by this rotation\n"
                 "vector (degrees, radar frame, q_BR ⊗ Exp(θ)), e.g. 0,80,0 (the\n"
                 "paper's 80° about the radar y axis); replaces the scenario's\n"
                 "estimator.radar_rotation_prior_error_deg")
      ->type_name("X,Y,Z")
      ->check(CLI::Validator(rotationPriorProblem, ""));
  cmd.add_option("--estimator-config", args.estimator_config, kEstimatorConfigHelp)
      ->type_name("FILE");
}

const char* const kEstimatorConfigHelp =
    "YAML of estimator settings applied over every configuration's\n"
    "preset and the harness's settings (estimator keys and radar:;\n"
    "under rio:/vio:/radvio:/rrxio: for one only; see\n"
    "docs/estimator.md, 'Settings')";

sim::EstimatorSettings estimatorSettings(const EstimatorArgs& args, sim::EstimatorSettings base) {
  if (args.estimator_config) {
    base.overrides = estimator::loadOdometryOverrides(*args.estimator_config);
  }
  if (args.radar_prior_error_deg) {
    base.radar_rotation_prior_error_deg = *parseRotationVector(*args.radar_prior_error_deg);
  }
  return base;
}

void addForceOption(CLI::App& cmd, bool& force) {
  cmd.add_flag("--force", force,
               "replace an earlier complete run in the output folder: only the files\n"
               "its manifest.txt lists are removed (docs/run-folders.md)");
}

namespace {
eval::OutputFolder noteReplaced(eval::OutputFolder folder) {
  if (folder.replaced() == eval::FolderState::kIncomplete) {
    std::cerr << "note: " << folder.path() << " held a run that did not finish: replaced\n";
  } else if (folder.replaced() == eval::FolderState::kComplete) {
    std::cerr << "note: " << folder.path() << " held an earlier run: its files removed (--force)\n";
  }
  return folder;
}
}  // namespace

eval::OutputFolder claimRunFolder(const std::string& parent, const std::string& name, bool force) {
  return noteReplaced(eval::OutputFolder::inside(parent, name, force));
}

eval::OutputFolder claimFolder(const std::string& dir, bool force, const std::string& what) {
  return noteReplaced(eval::OutputFolder::at(dir, force, what));
}

void printFaultReport(const sim::FaultCounts& counts) {
  std::string line;
  for (const auto& [name, n] : counts) line += " " + name + "=" + std::to_string(n);
  std::printf("  faults injected:%s\n", line.empty() ? " none happened" : line.c_str());
}

namespace {
std::string cell(const std::optional<double>& x, const char* format) {
  if (!x) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, *x);
  return buf;
}
// "radar rotation error: 80.0° at start, 12.3° at +5 s, ..., 0.8° final (t 190.2 s)"
void printExtrinsicErrors(const std::string& name, const std::vector<eval::ExtrinsicError>& e) {
  if (e.empty()) return;
  std::printf("  %-7s radar rotation error: %.1f° at start", name.c_str(), e.front().rotation_deg);
  size_t i = 0;
  for (const double after_s : {5.0, 10.0, 30.0}) {
    const TimeNs t = e.front().t_ns + secondsToNs(after_s);
    while (i + 1 < e.size() && e[i].t_ns < t) ++i;
    if (e[i].t_ns >= t) std::printf(", %.2f° at +%.0f s", e[i].rotation_deg, after_s);
  }
  std::printf(", %.2f° final (t %.1f s)\n", e.back().rotation_deg, nsToSeconds(e.back().t_ns));
}

}  // namespace

eval::RunMetrics finishRun(const std::string& run_dir, const eval::RunOutput& run,
                           const sim::RunPipeline& pipeline, bool figures) {
  const eval::RunMetrics m = sim::writeRunResults(run_dir, run, pipeline);
  std::printf("%s: %s m, %s s, real-time factor %s\n", m.scenario.c_str(),
              cell(m.length_m, "%.1f").c_str(), cell(m.duration_s, "%.1f").c_str(),
              cell(m.real_time_factor, "%.2f").c_str());
  for (const eval::ConfigurationMetrics& c : m.configurations) {
    std::printf("  %-7s %-6s APE %s m  RPE10 %s m  drift %s cm/m  %s ms/image  %s ms/scan%s%s\n",
                c.name.c_str(), c.failed ? "FAILED" : "ok", cell(c.ape_m, "%.3f").c_str(),
                cell(c.rpe10_m, "%.3f").c_str(), cell(c.drift_cm_per_m, "%.2f").c_str(),
                cell(c.ms_per_image, "%.2f").c_str(), cell(c.ms_per_radar_scan, "%.3f").c_str(),
                c.failed ? "  reason: " : "", c.failed ? c.failure_reason.c_str() : "");
    std::string rejected;
    for (const auto& [name, n] : c.rejected) {
      if (n > 0) rejected += " " + name + "=" + std::to_string(n);
    }
    if (!rejected.empty()) std::printf("          rejected:%s\n", rejected.c_str());
    if (const eval::LeftOut& l = c.left_out; l.poses() > 0) {
      std::printf("          scored where the ground truth is: left out %lld poses (%lld in the "
                  "%.2f s before it starts, %lld in the %.2f s after it ends, %lld in its gaps)\n",
                  static_cast<long long>(l.poses()), static_cast<long long>(l.before), l.before_s,
                  static_cast<long long>(l.after), l.after_s, static_cast<long long>(l.in_gaps));
    }
  }
  if (run.radar_extrinsic_truth) {
    for (const eval::ConfigurationOutput& c : pipeline.outputs()) {
      printExtrinsicErrors(c.name, eval::extrinsicErrors(c.radar_extrinsic, *run.radar_extrinsic_truth));
    }
  }
  if (figures) {
    const rvio::process::ProcessResult r =
        eval::runPlotScript(std::string(RVIO_SOURCE_DIR) + "/tools/plot_run.py", run_dir);
    if (r.exit_code != 0) std::cerr << "figures: " << r.output;
  }
  std::printf("  run folder: %s\n", run_dir.c_str());
  return m;
}

}  // namespace rvio::tools
