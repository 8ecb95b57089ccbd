// radvio suite [SCENARIOS...]: a campaign of scenarios (rvio/sim/harness/campaign.h): every
// scenario (x seed with --seeds) flown by its own `radvio run` process, several at a time, with a
// progress display, resumable; then the paper's results table.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "campaign_options.h"
#include "command.h"
#include "option_checks.h"
#include "run_common.h"
#include "rvio/estimator/odometry_overrides.h"
#include "rvio/eval/results_table.h"
#include "rvio/process/process.h"
#include "rvio/sim/harness/expected_outcome.h"
#include "rvio/sim/harness/campaign.h"

namespace rvio::tools {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> defaultScenarios() {
  std::vector<std::string> out;
  const fs::path dir = fs::path(RVIO_SOURCE_DIR) / "scenarios";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".yaml" && e.path().stem() != "default") {
      out.push_back(e.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct SuiteArgs {
  std::vector<std::string> scenario_files;
  std::string out = "runs/suite";
  int jobs = 2;
  std::string configs = "rio,vio,radvio,rrxio";
  std::optional<uint64_t> seed, seeds, seed_base;
  std::optional<std::string> estimator_config;
  bool no_figures = false, force = false;
};

int runSuite(const SuiteArgs& args) {
  sim::CampaignSpec spec;
  spec.name = "suite";
  spec.scenario_files = args.scenario_files;
  if (spec.scenario_files.empty()) spec.scenario_files = defaultScenarios();
  if (spec.scenario_files.empty()) throw UsageError("no scenario files given and none in scenarios/");
  spec.configurations = configurationList(args.configs);
  spec.seed = args.seed;
  spec.out = args.out;
  spec.runs_subdir = "";  // the suite's run folders: DIR/<scenario>/
  applySeedOptions(spec, args.seeds, args.seed_base);
  const std::string& out = args.out;
  sim::CampaignRunOptions options;
  options.run_args = {"--configs", args.configs};
  if (args.no_figures) options.run_args.push_back("--no-figures");
  if (args.estimator_config) {
    const std::string file = fs::absolute(*args.estimator_config).string();
    estimator::loadOdometryOverrides(file);  // a bad file: one error, nothing flown
    options.run_args.insert(options.run_args.end(), {"--estimator-config", file});
  }
  options.jobs_at_once = args.jobs;
  options.force = args.force;
  const sim::CampaignPlan plan = sim::planCampaign(spec);
  const sim::CampaignOutcome outcome =
      sim::flyCampaign(plan, process::selfExecutable("radvio"), options);
  if (outcome.interrupted) return 130;

  std::vector<std::string> dirs;
  for (const sim::CampaignRunSpec& r : plan.runs) {
    if (fs::exists(fs::path(r.run_dir) / "metrics.json")) dirs.push_back(r.run_dir);
  }
  if (dirs.empty()) {
    std::cerr << "radvio suite: no scenario produced results\n";
    return 1;
  }
  const std::vector<eval::RunMetrics> runs = eval::inPaperOrder(eval::readRuns(dirs));
  const eval::ResultsTable table = eval::writeResultsTable(runs, out);
  std::printf("\n%s\n", table.markdown.c_str());
  int violations = 0;
  for (const sim::CampaignRunSpec& r : plan.runs) {
    const fs::path metrics = fs::path(r.run_dir) / "metrics.json";
    if (!fs::exists(metrics) || spec.seeds) continue;  // with seeds: over the campaign, below
    try {
      const auto expected = sim::loadExpectedOutcome(r.source_file);
      for (const std::string& v :
           sim::checkExpectedOutcome(expected, eval::readRunMetrics(metrics.string()))) {
        std::printf("expected outcome not met: %s: %s\n", r.name.c_str(), v.c_str());
        ++violations;
      }
    } catch (const std::exception& e) {
      std::printf("%s: %s\n", r.name.c_str(), e.what());
    }
  }
  if (spec.seeds) {  // the statistics over the seeds, and the bounds on them
    violations = printCampaignViolations(plan, mergeCampaignRuns(plan));
  }
  std::printf("suite: %zu runs; %d without results, %d expectations not met; table in "
              "%s/results.md and results.csv\n",
              plan.runs.size(), outcome.failed, violations, out.c_str());
  return outcome.failed ? 1 : 0;
}

CommandRun defineSuite(CLI::App& cmd) {
  auto args = std::make_shared<SuiteArgs>();
  cmd.footer("Fly scenarios in parallel processes (radvio run each, logs in DIR/logs/) with a\n"
             "progress display, then write DIR/results.md and DIR/results.csv (the paper's\n"
             "table) and check each scenario's expected outcome. A campaign (docs/campaigns.md):\n"
             "a run folder that is complete is not flown again (--force re-flies it); the run\n"
             "list is DIR/runs.csv; --seeds N flies each scenario with N seeds.");
  cmd.add_option("SCENARIOS", args->scenario_files,
                 "scenario files (default: scenarios/*.yaml but default.yaml)")
      ->check(CLI::ExistingFile.description(""))
      ->type_name("");
  cmd.add_option("--out", args->out, "folder of the run folders and the table")
      ->type_name("DIR")
      ->capture_default_str();
  cmd.add_option("--jobs", args->jobs, "scenarios flown at a time")
      ->type_name("N")
      ->check(integerIn(1, 64))
      ->capture_default_str();
  addConfigurationsOption(cmd, args->configs, "passed to radvio run");
  addSeedOption(cmd, args->seed, "sensor-noise seed, replacing every scenario's");
  addMonteCarloOptions(cmd, args->seeds, args->seed_base, "run folders DIR/<scenario>_s<seed>/");
  cmd.add_flag("--force", args->force, "re-fly scenarios whose run folder is complete");
  cmd.add_option("--estimator-config", args->estimator_config,
                 "passed to radvio run (checked first):\n" + std::string(kEstimatorConfigHelp))
      ->type_name("FILE");
  cmd.add_flag("--no-figures", args->no_figures, "passed to radvio run");
  return [args] { return runSuite(*args); };
}

const CommandRegistration reg{"suite", &defineSuite};

}  // namespace
}  // namespace rvio::tools
