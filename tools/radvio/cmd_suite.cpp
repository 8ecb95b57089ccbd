// radvio suite [SCENARIOS...]: every scenario flown by its own `radvio run` process (posix_spawn:
// never a fork of a process that has OSMesa or MuJoCo state), several at a time, with a progress
// display; then the paper's results table.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "args.h"
#include "command.h"
#include "rvio/eval/results_table.h"
#include "rvio/sim/expected_outcome.h"

extern char** environ;

namespace rvio::tools {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Job {
  std::string scenario_file, name, progress_file, log_file;
  pid_t pid = -1;
  bool started = false, done = false;
  int exit_code = -1;
  double sim_s = 0, total_s = 0, wall_s = 0;
};

std::string selfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("radvio") : p.string();
}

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

std::string scenarioName(const std::string& file) {
  try {
    const YAML::Node n = YAML::LoadFile(file)["name"];
    if (n && n.IsScalar()) return n.Scalar();
  } catch (const YAML::Exception&) {
    // radvio run reports the problem in its log
  }
  return fs::path(file).stem().string();
}

void start(Job& job, const std::vector<std::string>& run_args) {
  std::vector<std::string> argv = {selfExe(), "run", job.scenario_file, "--progress",
                                   job.progress_file};
  argv.insert(argv.end(), run_args.begin(), run_args.end());
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, job.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  const int rc = posix_spawn(&job.pid, cargv[0], &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  job.started = true;
  if (rc != 0) {
    job.done = true;
    job.exit_code = 127;
    std::ofstream(job.log_file) << "cannot start " << argv[0] << ": " << std::strerror(rc) << "\n";
  }
}

void readProgress(Job& job) {
  std::ifstream in(job.progress_file);
  double a, b, c;
  if (in >> a >> b >> c) {
    job.sim_s = a;
    job.total_s = b;
    job.wall_s = c;
  }
}

std::string statusLine(const std::vector<Job>& jobs, double elapsed_s) {
  size_t done = 0;
  double sim_left = 0, rate = 0;
  std::string running;
  for (const Job& j : jobs) {
    if (j.done) {
      ++done;
      continue;
    }
    sim_left += j.total_s > 0 ? j.total_s - j.sim_s : 60.0;
    if (!j.started) continue;
    char buf[128];
    const double rtf = j.wall_s > 0 ? j.sim_s / j.wall_s : 0;
    const double eta = rtf > 0 ? (j.total_s - j.sim_s) / rtf : 0;
    if (rtf > 0) rate += rtf;
    std::snprintf(buf, sizeof buf, "  %s %.0f/%.0f s (%.2fx, ETA %.0f s)", j.name.c_str(), j.sim_s,
                  j.total_s, rtf, eta);
    running += buf;
  }
  char head[96];
  std::snprintf(head, sizeof head, "[%zu/%zu done, %.0f s, suite ETA %s]", done, jobs.size(),
                elapsed_s, rate > 0 ? (std::to_string(static_cast<int>(sim_left / rate)) + " s").c_str()
                                    : "?");
  return head + running;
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

    std::vector<Job> jobs;
    for (const std::string& f : files) {
      if (!fs::is_regular_file(f)) throw UsageError("no such scenario file: " + f);
      Job j;
      j.scenario_file = f;
      j.name = scenarioName(f);
      j.progress_file = (fs::path(out) / "logs" / (j.name + ".progress")).string();
      j.log_file = (fs::path(out) / "logs" / (j.name + ".log")).string();
      fs::remove(j.progress_file);
      jobs.push_back(j);
    }
    const bool tty = isatty(1);
    const auto t0 = Clock::now();
    auto last_print = t0 - std::chrono::hours(1);
    while (true) {
      int running = 0;
      for (Job& j : jobs) running += j.started && !j.done;
      for (Job& j : jobs) {
        if (running >= jobs_at_once) break;
        if (!j.started) {
          start(j, run_args);
          ++running;
        }
      }
      for (Job& j : jobs) {
        if (!j.started || j.done) continue;
        readProgress(j);
        int status = 0;
        if (waitpid(j.pid, &status, WNOHANG) == j.pid) {
          j.done = true;
          j.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
          readProgress(j);
          std::printf("%s%s: %s (%.1f s simulated, %.2fx real time)\n", tty ? "\r\033[K" : "",
                      j.name.c_str(), j.exit_code == 0 ? "done" : "FAILED, see its log",
                      j.sim_s, j.wall_s > 0 ? j.sim_s / j.wall_s : 0.0);
        }
      }
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      const bool all_done = std::all_of(jobs.begin(), jobs.end(), [](const Job& j) { return j.done; });
      if (all_done) break;
      if (tty) {
        std::printf("\r\033[K%s", statusLine(jobs, elapsed).c_str());
        std::fflush(stdout);
      } else if (Clock::now() - last_print > std::chrono::seconds(10)) {
        std::printf("%s\n", statusLine(jobs, elapsed).c_str());
        std::fflush(stdout);
        last_print = Clock::now();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    const double total = std::chrono::duration<double>(Clock::now() - t0).count();

    std::vector<std::string> dirs;
    int crashed = 0;
    for (const Job& j : jobs) {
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
    for (const Job& j : jobs) {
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

const CommandRegistration reg{"suite", "fly many scenarios in parallel, then the results table",
                              &runSuite};

}  // namespace
}  // namespace rvio::tools
