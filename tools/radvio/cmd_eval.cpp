// radvio eval GT.tum EST.tum: scores any estimate against any ground truth (evo's definitions).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "command.h"
#include "option_checks.h"
#include "rvio/eval/drift.h"
#include "rvio/eval/run_metrics.h"

namespace rvio::tools {
namespace {

std::string value(const std::optional<double>& x, const char* unit) {
  if (!x) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f %s", *x, unit);
  return buf;
}

void printStats(const char* label, const std::optional<eval::ErrorStats>& s, const char* count) {
  std::printf("%-44s", label);
  if (!s) {
    std::printf("-  (cannot be computed: no %s)\n", count);
    return;
  }
  std::printf("rmse %.4f  mean %.4f  median %.4f  std %.4f  min %.4f  max %.4f  (%zu %s)\n",
              s->rmse,
              s->mean,
              s->median,
              s->std,
              s->min,
              s->max,
              s->count,
              count);
}

struct EvalArgs {
  std::string gt_path, est_path;
  std::optional<std::string> json;
  std::string name = "estimate";
  double max_gt_gap_s = 0.02, t_offset_s = 0, delta_m = 10;
  std::optional<double> length_m;
};

int runEval(const EvalArgs& args) {
  eval::EvaluationOptions options;
  options.association.max_gap_ns = secondsToNs(args.max_gt_gap_s);
  options.association.estimate_offset_ns = secondsToNs(args.t_offset_s);
  options.rpe_delta_m = args.delta_m;
  options.path_length_m = args.length_m;
  const std::string& gt_path = args.gt_path;
  const std::string& est_path = args.est_path;
  const eval::Trajectory gt = eval::readTum(gt_path);
  if (gt.empty()) throw std::runtime_error(gt_path + ": no pose in the file");
  const eval::Trajectory est = eval::readTum(est_path, eval::NonFiniteValues::kAccept);
  if (est.empty()) throw std::runtime_error(est_path + ": no pose in the file");

  eval::ConfigurationMetrics m;
  eval::Association a;
  try {
    m = eval::evaluateConfiguration(args.name, gt, est, options);
    a = eval::associate(gt, est, options.association);
  } catch (const std::invalid_argument& e) {  // a stamp without ground truth: name both files
    throw std::runtime_error(est_path + " against " + gt_path + ": " + e.what());
  }
  const double length = options.path_length_m.value_or(eval::pathLength(gt));

  std::printf("ground truth  %s  (%zu poses, %.3f m)\n", gt_path.c_str(), gt.size(), length);
  std::printf(
      "estimate      %s  (%zu poses; ground truth interpolated at each stamp, "
      "longest interval %.3f ms)\n",
      est_path.c_str(),
      est.size(),
      nsToSeconds(a.largest_gap_ns) * 1e3);
  std::printf("status        %s%s%s\n",
              m.failed ? "failed" : "ok",
              m.failed ? ": " : "",
              m.failure_reason.c_str());
  printStats("APE, origin-aligned [m]", m.ape, "poses");
  char label[2][64];
  std::snprintf(
      label[0], sizeof label[0], "RPE %g m, consecutive, pairs from EST [m]", options.rpe_delta_m);
  std::snprintf(
      label[1], sizeof label[1], "RPE %g m, all pairs, pairs from EST [m]", options.rpe_delta_m);
  printStats(label[0], m.rpe10, "pairs");
  printStats(label[1], m.rpe10_all_pairs, "pairs");
  std::printf("%-44s%s\n", "final drift", value(m.drift_cm_per_m, "cm/m").c_str());
  std::printf(
      "%-44s%s\n", "return-to-start drift", value(m.return_to_start_cm_per_m, "cm/m").c_str());

  if (const auto& out = args.json) {
    eval::RunMetrics run;
    run.scenario = std::filesystem::path(est_path).stem().string();
    run.length_m = length;
    run.duration_s = nsToSeconds(gt.back().t_ns - gt.front().t_ns);
    run.configurations.push_back(m);
    eval::writeRunMetrics(*out, run);
    std::printf("wrote %s\n", out->c_str());
  }
  return 0;
}

CommandRun defineEval(CLI::App& cmd) {
  auto args = std::make_shared<EvalArgs>();
  cmd.footer(
      "Score an estimated trajectory against ground truth, both TUM files\n"
      "('t tx ty tz qx qy qz qw'). Every estimated pose is compared with the ground truth\n"
      "at exactly its stamp: position interpolated linearly, attitude by slerp between the\n"
      "two ground-truth samples around it. A stamp outside the ground truth, or between\n"
      "samples more than --max-gt-gap apart, is an error (exit 1). APE: translation RMSE\n"
      "after alignment by the first pose (evo --align_origin). RPE over --delta metres,\n"
      "pairs from the estimate (evo's default): consecutive segments, and all pairs\n"
      "(+-10% tolerance, evo --all_pairs). Final drift and return-to-start drift in cm/m\n"
      "of ground-truth path length. Failures (NaN, divergence, early stop) are reported,\n"
      "exit code 0.");
  cmd.add_option("GT.tum", args->gt_path, "the ground truth")->required()->type_name("");
  cmd.add_option("EST.tum", args->est_path, "the estimate")->required()->type_name("");
  cmd.add_option("--json", args->json, "also write the metrics as metrics.json-style JSON to OUT")
      ->type_name("OUT");
  cmd.add_option("--name", args->name, "configuration name used in the JSON")
      ->type_name("LABEL")
      ->capture_default_str();
  cmd.add_option("--max-gt-gap", args->max_gt_gap_s,
                 "longest ground-truth interval interpolated over [s]")
      ->type_name("S")
      ->check(numberIn(0.0, 1e3))
      ->capture_default_str();
  cmd.add_option("--t-offset", args->t_offset_s, "offset added to the estimate's stamps [s]")
      ->type_name("S")
      ->check(numberIn(-1e9, 1e9))
      ->capture_default_str();
  cmd.add_option("--delta", args->delta_m, "RPE segment length [m]")
      ->type_name("M")
      ->check(numberIn(1e-6, 1e9))
      ->capture_default_str();
  cmd.add_option("--length", args->length_m, "ground-truth path length [m] (default: from GT.tum)")
      ->type_name("M")
      ->check(numberIn(1e-9, 1e12));
  return [args] { return runEval(*args); };
}

const CommandRegistration reg{"eval", &defineEval};

}  // namespace
}  // namespace rvio::tools
