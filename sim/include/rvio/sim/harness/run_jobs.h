// Flying many scenarios at once, each in its own `radvio run` process (rvio/process: spawned,
// never a fork of a process that holds OSMesa or MuJoCo state), a few at a time, with a progress
// display. The campaign runner's (campaign.h) executor.
//
// Each child runs `EXE run SCENARIO --progress PROGRESS_FILE RUN_ARGS... EXTRA_ARGS...`, its stdout and stderr
// in LOG_FILE; it rewrites the progress file with "sim_s total_s wall_s" every simulated second.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace rvio::sim {

struct RunJob {
  std::string scenario_file, name;     ///< name: the run folder's (the scenario's `name`)
  std::string progress_file, log_file;
  std::vector<std::string> extra_args;  ///< after the run arguments, for this job alone
  // filled while running
  bool started = false, done = false;
  int exit_code = -1;  ///< 128 + N if killed by signal N, 127 if it could not start
  double sim_s = 0, total_s = 0, wall_s = 0;
};

/// The `name:` of a scenario file, or the file's stem if it has none / cannot be read.
std::string scenarioNameOf(const std::string& scenario_file);

/// A job for `scenario_file` with its progress and log files in `log_dir` (created).
RunJob makeRunJob(const std::string& scenario_file, const std::string& log_dir);

struct RunJobsOptions {
  int jobs_at_once = 2;
  std::FILE* out = stdout;  ///< the progress display
  /// Called in the runner as each job ends (e.g. to mark its run folder complete).
  std::function<void(RunJob&)> on_finished;
  int already_done = 0;  ///< runs of the same campaign not flown (complete): shown in the count
};

struct RunJobsResult {
  double wall_s = 0;
  int failed = 0;            ///< jobs that ended with a non-zero code
  bool interrupted = false;  ///< SIGINT or SIGTERM arrived: the running children were stopped
};

/// Runs every job, `jobs_at_once` at a time; prints a line per finished job and a status line
/// (runs done/total, failures so far, elapsed, ETA; rewritten in place on a terminal, one every
/// 10 s otherwise) to `out`. SIGINT or SIGTERM stops the running children (their exit codes
/// record the signal), starts no more and returns.
RunJobsResult runJobs(std::vector<RunJob>& jobs, const std::string& exe,
                      const std::vector<std::string>& run_args, const RunJobsOptions& options);

}  // namespace rvio::sim
