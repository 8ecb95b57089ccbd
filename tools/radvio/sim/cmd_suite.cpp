// radvio suite [SCENARIOS...]: every scenario flown by its own `radvio run` process
// (rvio/sim/harness/run_jobs.h), several at a time, with a progress display; then the paper's
// results table.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "command.h"
#include "option_checks.h"
#include "run_common.h"
#include "rvio/estimator/odometry_overrides.h"
#include "rvio/eval/results_table.h"
#include "rvio/process/process.h"
#include "rvio/sim/harness/expected_outcome.h"
#include "rvio/sim/harness/run_jobs.h"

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
  std::optional<uint64_t> seed;
  std::optional<std::string> estimator_config;
  bool no_figures = false;
};

int runSuite(const SuiteArgs& args) {
  std::vector<std::string> files = args.scenario_files;
  if (files.empty()) files = defaultScenarios();
  if (files.empty()) throw UsageError("no scenario files given and none in scenarios/");
  const std::string& out = args.out;
  fs::create_directories(fs::path(out) / "logs");
  std::vector<std::string> run_args = {"--out", out, "--configs", args.configs};
  if (args.seed) run_args.insert(run_args.end(), {"--seed", std::to_string(*args.seed)});
  if (args.no_figures) run_args.push_back("--no-figures");
  if (args.estimator_config) {
    const std::string file = fs::absolute(*args.estimator_config).string();
    estimator::loadOdometryOverrides(file);  // a bad file: one error, nothing flown
    run_args.insert(run_args.end(), {"--estimator-config", file});
  }

  std::vector<sim::RunJob> jobs;
  for (const std::string& f : files) {
    jobs.push_back(sim::makeRunJob(f, (fs::path(out) / "logs").string()));
  }
  const double total = sim::runJobs(jobs, process::selfExecutable("radvio"), run_args, args.jobs);

  std::vector<std::string> dirs;
  int crashed = 0;
  for (const sim::RunJob& j : jobs) {
    const fs::path metrics = fs::path(out) / j.name / "metrics.json";
    if (j.exit_code == 0 && fs::exists(metrics)) {
      dirs.push_back((fs::path(out) / j.name).string());
    } else {
      ++crashed;
      std::printf("%s: no results (exit %d), log %s\n", j.name.c_str(), j.exit_code,
                  j.log_file.c_str());
    }
  }
  if (dirs.empty()) {
    std::cerr << "radvio suite: no scenario produced results\n";
    return 1;
  }
  const std::vector<eval::RunMetrics> runs = eval::inPaperOrder(eval::readRuns(dirs));
  const eval::ResultsTable table = eval::writeResultsTable(runs, out);
  std::printf("\n%s\n", table.markdown.c_str());
  int violations = 0;
  for (const sim::RunJob& j : jobs) {
    const fs::path metrics = fs::path(out) / j.name / "metrics.json";
    if (!fs::exists(metrics)) continue;
    try {
      const auto expected = sim::loadExpectedOutcome(j.scenario_file);
      for (const std::string& v :
           sim::checkExpectedOutcome(expected, eval::readRunMetrics(metrics.string()))) {
        std::printf("expected outcome not met: %s: %s\n", j.name.c_str(), v.c_str());
        ++violations;
      }
    } catch (const std::exception& e) {
      std::printf("%s: %s\n", j.name.c_str(), e.what());
    }
  }
  std::printf("suite: %zu scenarios in %.1f s wall; %d without results, %d expectations not met; "
              "table in %s/results.md and results.csv\n",
              jobs.size(), total, crashed, violations, out.c_str());
  return crashed ? 1 : 0;
}

CommandRun defineSuite(CLI::App& cmd) {
  auto args = std::make_shared<SuiteArgs>();
  cmd.footer("Fly scenarios in parallel processes (radvio run each, logs in DIR/logs/) with a\n"
             "progress display, then write DIR/results.md and DIR/results.csv (the paper's\n"
             "table) and check each scenario's expected outcome.");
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
  addSeedOption(cmd, args->seed, "passed to radvio run");
  cmd.add_option("--estimator-config", args->estimator_config,
                 "passed to radvio run (checked first):\n" + std::string(kEstimatorConfigHelp))
      ->type_name("FILE");
  cmd.add_flag("--no-figures", args->no_figures, "passed to radvio run");
  return [args] { return runSuite(*args); };
}

const CommandRegistration reg{"suite", &defineSuite};

}  // namespace
}  // namespace rvio::tools
