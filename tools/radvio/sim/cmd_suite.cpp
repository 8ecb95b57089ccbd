// radvio suite [SCENARIOS...]: every scenario flown by its own `radvio run` process (posix_spawn:
// never a fork of a process that has OSMesa or MuJoCo state), several at a time, with a progress
// display; then the paper's results table.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "args.h"
#include "command.h"
#include "run_common.h"
#include "rvio/estimator/radar/odometry_overrides.h"
#include "rvio/eval/results_table.h"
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

int runSuite(const std::vector<std::string>& args) {
  ArgParser p("radvio suite",
              "Fly scenarios in parallel processes (radvio run each, logs in DIR/logs/) with a\n"
              "progress display, then write DIR/results.md and DIR/results.csv (the paper's\n"
              "table) and check each scenario's expected outcome.");
  p.positional("SCENARIOS", "scenario files (default: scenarios/*.yaml but default.yaml)", -1, 0)
      .option("out", "DIR", "folder of the run folders and the table", "runs/suite")
      .option("jobs", "N", "scenarios flown at a time", "2")
      .option("configs", "LIST", "passed to radvio run", "rio,vio,radvio,rrxio")
      .option("seed", "N", "passed to radvio run")
      .option("estimator-config", "FILE", "passed to radvio run (checked first):\n" +
                                              std::string(kEstimatorConfigHelp))
      .flag("no-figures", "passed to radvio run");
  try {
    if (!p.parse(args)) return 0;
    const int jobs_at_once = static_cast<int>(p.getInt("jobs", 1, 64));
    std::vector<std::string> files = p.positionals();
    if (files.empty()) files = defaultScenarios();
    if (files.empty()) throw UsageError("no scenario files given and none in scenarios/");
    const std::string out = p.get("out");
    fs::create_directories(fs::path(out) / "logs");
    std::vector<std::string> run_args = {"--out", out, "--configs", p.get("configs")};
    if (p.has("seed")) run_args.insert(run_args.end(), {"--seed", p.get("seed")});
    if (p.has("no-figures")) run_args.push_back("--no-figures");
    if (p.has("estimator-config")) {
      const std::string file = fs::absolute(p.get("estimator-config")).string();
      estimator::radar::loadOdometryOverrides(file);  // a bad file: one error, nothing flown
      run_args.insert(run_args.end(), {"--estimator-config", file});
    }

    std::vector<sim::RunJob> jobs;
    for (const std::string& f : files) {
      if (!fs::is_regular_file(f)) throw UsageError("no such scenario file: " + f);
      jobs.push_back(sim::makeRunJob(f, (fs::path(out) / "logs").string()));
    }
    const double total = sim::runJobs(jobs, sim::selfExecutable(), run_args, jobs_at_once);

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
  } catch (const UsageError& e) {
    std::cerr << "radvio suite: " << e.what() << "\n\n" << p.help();
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "radvio suite: " << e.what() << "\n";
    return 1;
  }
}

const CommandRegistration reg{"suite", &runSuite};

}  // namespace
}  // namespace rvio::tools
