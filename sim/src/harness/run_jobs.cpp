#include "rvio/sim/harness/run_jobs.h"

#include <unistd.h>

#include <csignal>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "rvio/process/process.h"

namespace rvio::sim {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Starts `job`'s child; a program that cannot start is a job ended with 127, its log saying why.
std::optional<process::Child> start(RunJob& job, const std::string& exe,
                                    const std::vector<std::string>& run_args) {
  std::vector<std::string> argv = {exe, "run", job.scenario_file, "--progress", job.progress_file};
  argv.insert(argv.end(), run_args.begin(), run_args.end());
  argv.insert(argv.end(), job.extra_args.begin(), job.extra_args.end());
  job.started = true;
  try {
    return process::spawn(argv, {process::Output::toFile(job.log_file), ""});
  } catch (const std::runtime_error& e) {
    job.done = true;
    job.exit_code = 127;
    std::ofstream(job.log_file) << e.what() << "\n";
    return std::nullopt;
  }
}

void readProgress(RunJob& job) {
  std::ifstream in(job.progress_file);
  double a, b, c;
  if (in >> a >> b >> c) {
    job.sim_s = a;
    job.total_s = b;
    job.wall_s = c;
  }
}

// SIGINT / SIGTERM while jobs run: stop them, start no more.
volatile std::sig_atomic_t g_stop = 0;
void onStopSignal(int) { g_stop = 1; }

// Installs the stop handler for the lifetime of a runJobs call, restoring the previous ones.
class StopSignals {
 public:
  StopSignals() {
    g_stop = 0;
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

std::string statusLine(const std::vector<RunJob>& jobs, int already_done, double elapsed_s) {
  size_t done = 0, failed = 0;
  double sim_left = 0, rate = 0;
  // a job not started yet: as long as the mean of those whose length is known (else 60 s)
  double known_s = 0;
  int known = 0;
  for (const RunJob& j : jobs) {
    if (j.total_s > 0) {
      known_s += j.total_s;
      ++known;
    }
  }
  const double typical_s = known > 0 ? known_s / known : 60.0;
  std::string running;
  for (const RunJob& j : jobs) {
    if (j.done) {
      ++done;
      failed += j.exit_code != 0;
      continue;
    }
    sim_left += j.total_s > 0 ? j.total_s - j.sim_s : typical_s;
    if (!j.started) continue;
    char buf[128];
    const double rtf = j.wall_s > 0 ? j.sim_s / j.wall_s : 0;
    const double eta = rtf > 0 ? (j.total_s - j.sim_s) / rtf : 0;
    if (rtf > 0) rate += rtf;
    std::snprintf(buf, sizeof buf, "  %s %.0f/%.0f s (%.2fx, ETA %.0f s)", j.name.c_str(), j.sim_s,
                  j.total_s, rtf, eta);
    running += buf;
  }
  char head[160];
  std::snprintf(head, sizeof head, "[%zu/%zu runs done, %zu failed, %.0f s, ETA %s]",
                done + already_done, jobs.size() + already_done, failed, elapsed_s,
                rate > 0 ? (std::to_string(static_cast<int>(sim_left / rate)) + " s").c_str()
                         : "?");
  return head + running;
}

}  // namespace

std::string scenarioNameOf(const std::string& file) {
  try {
    const YAML::Node n = YAML::LoadFile(file)["name"];
    if (n && n.IsScalar()) return n.Scalar();
  } catch (const YAML::Exception&) {
    // radvio run reports the problem in its log
  }
  return fs::path(file).stem().string();
}

RunJob makeRunJob(const std::string& scenario_file, const std::string& log_dir) {
  fs::create_directories(log_dir);
  RunJob j;
  j.scenario_file = scenario_file;
  j.name = scenarioNameOf(scenario_file);
  j.progress_file = (fs::path(log_dir) / (j.name + ".progress")).string();
  j.log_file = (fs::path(log_dir) / (j.name + ".log")).string();
  fs::remove(j.progress_file);
  return j;
}

RunJobsResult runJobs(std::vector<RunJob>& jobs, const std::string& exe,
                      const std::vector<std::string>& run_args, const RunJobsOptions& options) {
  std::FILE* out = options.out;
  const bool tty = isatty(fileno(out));
  const StopSignals stop_signals;
  const auto t0 = Clock::now();
  auto last_print = t0 - std::chrono::hours(1);
  std::vector<std::optional<process::Child>> children(jobs.size());
  RunJobsResult result;
  while (true) {
    int running = 0;
    for (RunJob& j : jobs) running += j.started && !j.done;
    for (size_t i = 0; i < jobs.size() && running < options.jobs_at_once && !g_stop; ++i) {
      if (!jobs[i].started) {
        children[i] = start(jobs[i], exe, run_args);
        ++running;
      }
    }
    if (g_stop && !result.interrupted) {  // stop every child; their ends are reaped below
      result.interrupted = true;
      for (size_t i = 0; i < jobs.size(); ++i) {
        if (children[i] && !jobs[i].done) children[i]->kill(SIGTERM);
      }
    }
    for (size_t i = 0; i < jobs.size(); ++i) {
      RunJob& j = jobs[i];
      if (!children[i] || j.done) continue;
      readProgress(j);
      if (const std::optional<int> code = children[i]->poll()) {
        j.done = true;
        j.exit_code = *code;
        readProgress(j);
        if (options.on_finished) options.on_finished(j);  // may turn a success into a failure
        result.failed += j.exit_code != 0;
        std::fprintf(out, "%s%s: %s (%.1f s simulated, %.2fx real time)\n", tty ? "\r\033[K" : "",
                     j.name.c_str(), j.exit_code == 0 ? "done" : "FAILED, see its log", j.sim_s,
                     j.wall_s > 0 ? j.sim_s / j.wall_s : 0.0);
      }
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    const bool all_ended = std::all_of(jobs.begin(), jobs.end(), [&](const RunJob& j) {
      return j.done || (result.interrupted && !j.started);
    });
    if (all_ended) break;
    if (tty) {
      std::fprintf(out, "\r\033[K%s", statusLine(jobs, options.already_done, elapsed).c_str());
      std::fflush(out);
    } else if (Clock::now() - last_print > std::chrono::seconds(10)) {
      std::fprintf(out, "%s\n", statusLine(jobs, options.already_done, elapsed).c_str());
      std::fflush(out);
      last_print = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(g_stop ? 50 : 200));
  }
  if (tty) std::fprintf(out, "\r\033[K");
  std::fflush(out);
  result.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace rvio::sim
