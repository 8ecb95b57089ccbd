// radvio campaign FILE.yaml: a campaign file (rvio/sim/harness/campaign.h, docs/campaigns.md)
// flown run by run, each run by its own `radvio run` process, resumable, then merged.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "campaign_options.h"
#include "campaign_slurm.h"
#include "command.h"
#include "option_checks.h"
#include "run_common.h"
#include "rvio/eval/plots.h"
#include "rvio/process/process.h"
#include "rvio/sim/harness/campaign.h"
#include "rvio/sim/harness/expected_outcome.h"

namespace rvio::tools {

void addMonteCarloOptions(CLI::App& cmd, std::optional<uint64_t>& seeds,
                          std::optional<uint64_t>& seed_base, const std::string& what) {
  cmd.add_option("--seeds", seeds,
                 "Monte Carlo: fly every run with N seeds (S, S+1, ...): sensor noise,\n"
                 "turn-on biases and the estimators' prior errors drawn per seed;\n" + what)
      ->type_name("N")
      ->check(integerIn(1, 100000));
  cmd.add_option("--seed-base", seed_base, "the first seed of --seeds (default 1)")
      ->type_name("S");
}

void applySeedOptions(sim::CampaignSpec& spec, const std::optional<uint64_t>& seeds,
                      const std::optional<uint64_t>& seed_base) {
  if (seeds) spec.seeds = *seeds;
  if (seed_base) spec.seed_base = *seed_base;
  if (seed_base && !spec.seeds) throw UsageError("--seed-base S needs --seeds N");
  if (spec.seeds && spec.seed) throw UsageError("--seed and --seeds do not go together "
                                                "(--seed-base S sets the first seed)");
  if (!spec.seeds) return;
  const std::string problem = sim::checkSeedRange(*spec.seeds, spec.seed_base);
  if (!problem.empty()) throw UsageError("--seeds/--seed-base: " + problem);
}

eval::CampaignResults mergeCampaignRuns(const sim::CampaignPlan& plan) {
  const auto& configs = plan.spec.configurations;
  const std::string reference =
      std::find(configs.begin(), configs.end(), "radvio") != configs.end() ? "radvio"
                                                                           : configs.front();
  const eval::CampaignResults results = eval::mergeCampaign(sim::campaignRuns(plan), reference);
  eval::writeCampaignResults(results, plan.out_dir);
  const process::ProcessResult plot = eval::runPlotScript(
      std::string(RVIO_SOURCE_DIR) + "/tools/plot_campaign.py", plan.out_dir);
  if (plot.exit_code != 0) std::cerr << "campaign figures: " << plot.output;
  std::printf("\n%s\n", eval::formatCampaignResults(results).markdown.c_str());
  std::printf("campaign results: %s/campaign.md, campaign.csv, campaign.json, figures/\n",
              plan.out_dir.c_str());
  return results;
}

int printCampaignViolations(const sim::CampaignPlan& plan, const eval::CampaignResults& results) {
  std::map<std::string, sim::ExpectedOutcome> expected;
  for (const sim::CampaignRunSpec& r : plan.runs) {
    if (!expected.count(r.scenario)) expected[r.scenario] = sim::loadExpectedOutcome(r.source_file);
  }
  const std::vector<std::string> violations = sim::checkCampaignExpectations(results, expected);
  for (const std::string& v : violations) std::printf("expected outcome not met: %s\n", v.c_str());
  return static_cast<int>(violations.size());
}

namespace {

namespace fs = std::filesystem;

struct CampaignArgs {
  std::string file;
  std::optional<std::string> out;
  std::optional<int> only;
  std::optional<uint64_t> seeds, seed_base;
  int jobs = 2;
  bool force = false, check = false, figures = false;
  SlurmCommandArgs slurm;  // --executor slurm, --status, --resume, --merge (campaign_slurm.h)
};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

int runCampaignCommand(const CampaignArgs& args) {
  if (args.check && args.only) {
    throw UsageError("--check needs the merge of every run: run it without --only");
  }
  sim::CampaignSpec spec = sim::loadCampaignSpec(args.file);
  if (args.out) spec.out = *args.out;
  applySeedOptions(spec, args.seeds, args.seed_base);
  const sim::CampaignPlan plan = sim::planCampaign(spec);
  if (args.only && *args.only >= static_cast<int>(plan.runs.size())) {
    throw UsageError("--only " + std::to_string(*args.only) + ": the campaign has " +
                     std::to_string(plan.runs.size()) + " runs, numbered 0 to " +
                     std::to_string(plan.runs.size() - 1) + " (its runs.csv)");
  }
  sim::CampaignRunOptions options;
  options.run_args = {"--configs", joined(spec.configurations)};
  if (!args.figures) options.run_args.push_back("--no-figures");
  options.jobs_at_once = args.jobs;
  options.force = args.force;
  options.only = args.only;
  if (args.slurm.active()) {  // --executor slurm, --status, --merge (cmd_campaign_slurm.cpp)
    return runCampaignOnSlurm(args.file, plan, options, args.slurm, args.check);
  }
  std::printf("campaign %s: %zu runs (%zu scenarios%s%s), %zu configurations -> %s\n",
              spec.name.c_str(), plan.runs.size(), spec.scenario_files.size(),
              spec.sweep ? (" x " + std::to_string(spec.sweep->values.size()) + " values").c_str()
                         : "",
              spec.seeds ? (" x " + std::to_string(*spec.seeds) + " seeds").c_str() : "",
              spec.configurations.size(), plan.out_dir.c_str());
  std::fflush(stdout);
  const sim::CampaignOutcome outcome =
      sim::flyCampaign(plan, process::selfExecutable("radvio"), options);
  if (outcome.interrupted) return 130;
  if (args.only) return outcome.failed ? 1 : 0;  // one run of many: the merge comes at the end
  const eval::CampaignResults results = mergeCampaignRuns(plan);
  if (args.check) {
    const int violations = printCampaignViolations(plan, results);
    std::printf("campaign %s: %d expectations not met\n", spec.name.c_str(), violations);
    if (violations > 0) return 3;
  }
  return outcome.failed ? 1 : 0;
}

CommandRun defineCampaign(CLI::App& cmd) {
  auto args = std::make_shared<CampaignArgs>();
  cmd.footer(
      "Fly a campaign: scenarios x sweep values x seeds, each run by its own radvio run\n"
      "process (--jobs at a time, logs in DIR/logs/), then merge them. Writes DIR/runs.csv\n"
      "(index,scenario,variant,seed,run_dir,scenario_file: the run list any executor can\n"
      "use with --only K), DIR/scenarios/ (each run's scenario), DIR/configs/ (each run's\n"
      "effective scenario and every Monte Carlo draw), DIR/runs/<run>/ (the run folders).\n"
      "A run whose folder is complete is not flown again (--force re-flies it); a crashed\n"
      "or killed run is. The file format and the Monte Carlo draws: docs/campaigns.md.");
  cmd.add_option("FILE.yaml", args->file, "the campaign file")->required()->type_name("");
  cmd.add_option("--out", args->out, "the campaign folder (default: the file's out:, else\n"
                                     "runs/campaigns/<name>)")
      ->type_name("DIR");
  cmd.add_option("--only", args->only, "fly run K alone (0-based, runs.csv's index), no merge")
      ->type_name("K")
      ->check(integerIn(0, 100'000'000));
  cmd.add_flag("--force", args->force, "re-fly runs that are complete");
  addMonteCarloOptions(cmd, args->seeds, args->seed_base, "replaces the file's seeds:");
  cmd.add_option("--jobs", args->jobs, "runs flown at a time")
      ->type_name("N")
      ->check(integerIn(1, 64))
      ->capture_default_str();
  addSlurmOptions(cmd, args->slurm);
  cmd.add_flag("--figures", args->figures, "also draw each run's own figures");
  cmd.add_flag("--check", args->check,
               "exit 3 if a scenario's expected outcome is not met: its campaign\n"
               "bounds (failure_rate_min/max, ape_mean_max_m, ...) on the statistics\n"
               "over the seeds, its single-run bounds on every run (docs/scenarios.md)");
  return [args] { return runCampaignCommand(*args); };
}

const CommandRegistration reg{"campaign", &defineCampaign};

}  // namespace
}  // namespace rvio::tools
