// Running a campaign: the lock, the resume rule (the completion marker) and the runs flown by
// run_jobs.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "rvio/core/random.h"
#include "rvio/sim/harness/campaign.h"
#include "rvio/sim/harness/run_jobs.h"

namespace rvio::sim {

namespace {

namespace fs = std::filesystem;

std::string markerText(const CampaignRunSpec& run, const std::string& fingerprint) {
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(hashName(run.scenario_yaml + "\n" + fingerprint)));
  return "complete: run " + std::to_string(run.index) + ", seed " + std::to_string(run.seed) +
         ", scenario and program fnv1a64:" + hash + "\n";
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out.flush()) throw std::runtime_error(path + ": cannot be written");
  }
  fs::rename(tmp, path);
}

// Opens (creating) `path` and takes a non-blocking flock of `operation`; -1 when another process
// holds it, with the pid it wrote in `holder`.
int tryLock(const std::string& path, int operation, std::string& holder) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot be opened (" + std::strerror(errno) + ")");
  if (::flock(fd, operation | LOCK_NB) != 0) {
    holder = readText(path);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ::close(fd);
    return -1;
  }
  if (operation == LOCK_EX) {  // who holds it, for the message of the next one
    const std::string pid = "pid " + std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      // the lock holds without the note
    }
  }
  return fd;
}

// The run folder itself: metrics.json, and the manifest's last line `state: complete` where the
// program writes a manifest (docs/run-folders.md).
bool runFolderComplete(const std::string& dir) {
  if (!fs::exists(fs::path(dir) / "metrics.json")) return false;
  const fs::path manifest = fs::path(dir) / "manifest.txt";
  if (!fs::exists(manifest)) return true;
  std::string text = readText(manifest.string());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text.size() >= 15 && text.compare(text.size() - 15, 15, "state: complete") == 0;
}

}  // namespace

std::string campaignFingerprint(const std::string& exe, const std::vector<std::string>& run_args) {
  std::string s = exe;
  std::error_code ec;
  const auto size = fs::file_size(exe, ec);
  if (!ec) s += " size " + std::to_string(size);
  const auto time = fs::last_write_time(exe, ec);
  if (!ec) s += " mtime " + std::to_string(time.time_since_epoch().count());
  for (const std::string& a : run_args) s += " " + a;
  return s;
}

std::string runMarkerFile(const std::string& out_dir, const CampaignRunSpec& run) {
  return (fs::path(out_dir) / "complete" / run.name).string();
}

std::string runConfigFile(const std::string& out_dir, const CampaignRunSpec& run) {
  return (fs::path(out_dir) / "configs" / (run.name + ".yaml")).string();
}

bool runComplete(const std::string& out_dir, const CampaignRunSpec& run,
                 const std::string& fingerprint) {
  const std::string marker = runMarkerFile(out_dir, run);
  return runFolderComplete(run.run_dir) && fs::exists(marker) &&
         readText(marker) == markerText(run, fingerprint);
}

CampaignLock::CampaignLock(const std::string& out_dir, std::optional<int> only) {
  fs::create_directories(out_dir);
  const std::string path = (fs::path(out_dir) / "campaign.lock").string();
  std::string holder;
  campaign_fd_ = tryLock(path, only ? LOCK_SH : LOCK_EX, holder);
  if (campaign_fd_ < 0) {
    throw std::runtime_error(out_dir + ": another campaign is running in this folder" +
                             (holder.empty() ? "" : " (" + holder + ")") +
                             "; wait for it to end or choose another --out");
  }
  if (!only) return;
  fs::create_directories(fs::path(out_dir) / "logs");
  const std::string run_path =
      (fs::path(out_dir) / "logs" / ("run" + std::to_string(*only) + ".lock")).string();
  run_fd_ = tryLock(run_path, LOCK_EX, holder);
  if (run_fd_ < 0) {
    ::close(campaign_fd_);
    throw std::runtime_error(out_dir + ": run " + std::to_string(*only) +
                             " is being flown by another process" +
                             (holder.empty() ? "" : " (" + holder + ")"));
  }
}

CampaignLock::~CampaignLock() {
  if (run_fd_ >= 0) ::close(run_fd_);  // closing releases the flock
  if (campaign_fd_ >= 0) ::close(campaign_fd_);
}

CampaignOutcome runCampaign(const CampaignPlan& plan, const std::string& exe,
                            const CampaignRunOptions& options) {
  CampaignOutcome outcome;
  const std::string fingerprint = campaignFingerprint(exe, options.run_args);
  const std::string log_dir = (fs::path(plan.out_dir) / "logs").string();
  std::vector<RunJob> jobs;
  std::map<std::string, const CampaignRunSpec*> by_name;
  for (const CampaignRunSpec& run : plan.runs) {
    if (options.only && run.index != *options.only) continue;
    CampaignRunStatus status;
    status.index = run.index;
    status.name = run.name;
    status.log_file = (fs::path(log_dir) / (run.name + ".log")).string();
    if (!options.force && runComplete(plan.out_dir, run, fingerprint)) {
      status.skipped = true;
      ++outcome.skipped;
      outcome.runs.push_back(status);
      continue;
    }
    fs::remove(runMarkerFile(plan.out_dir, run));
    fs::create_directories(fs::path(runConfigFile(plan.out_dir, run)).parent_path());
    writeText(runConfigFile(plan.out_dir, run), run.config_yaml);
    RunJob job = makeRunJob(run.scenario_file, log_dir);
    // a folder radvio run keeps a manifest of is replaced by it (--force: even a complete one);
    // one without (a program older than manifests) is emptied here
    if (fs::exists(fs::path(run.run_dir) / "manifest.txt")) {
      job.extra_args.push_back("--force");
    } else {
      fs::remove_all(run.run_dir);
    }
    job.name = run.name;
    job.progress_file = (fs::path(log_dir) / (run.name + ".progress")).string();
    job.log_file = status.log_file;
    jobs.push_back(job);
    by_name[run.name] = &run;
    outcome.runs.push_back(status);
  }
  if (outcome.skipped > 0) {
    std::fprintf(options.out, "%d of %zu runs complete already (not flown again; --force re-flies "
                              "them)\n",
                 outcome.skipped, outcome.runs.size());
  }
  if (jobs.empty()) return outcome;

  std::vector<std::string> run_args = options.run_args;
  const std::string runs_parent = fs::path(plan.runs.front().run_dir).parent_path().string();
  run_args.insert(run_args.begin(), {"--out", runs_parent});
  fs::create_directories(runs_parent);
  RunJobsOptions o;
  o.jobs_at_once = options.jobs_at_once;
  o.out = options.out;
  o.already_done = outcome.skipped;
  o.on_finished = [&](RunJob& j) {
    const CampaignRunSpec& run = *by_name.at(j.name);
    if (j.exit_code == 0 && !runFolderComplete(run.run_dir)) {
      j.exit_code = 1;  // exited 0 without a complete folder: not complete
      std::ofstream(j.log_file, std::ios::app) << "radvio campaign: " << run.run_dir
                                               << " is not complete (metrics.json, manifest)\n";
    }
    if (j.exit_code == 0) {
      fs::create_directories(fs::path(runMarkerFile(plan.out_dir, run)).parent_path());
      writeText(runMarkerFile(plan.out_dir, run), markerText(run, fingerprint));
    }
  };
  const RunJobsResult r = runJobs(jobs, exe, run_args, o);
  outcome.wall_s = r.wall_s;
  outcome.interrupted = r.interrupted;
  for (const RunJob& j : jobs) {
    for (CampaignRunStatus& s : outcome.runs) {
      if (s.name != j.name) continue;
      s.exit_code = j.started ? j.exit_code : -1;
      outcome.flown += j.started;
      outcome.failed += j.started && j.exit_code != 0;
    }
  }
  return outcome;
}

CampaignOutcome flyCampaign(const CampaignPlan& plan, const std::string& exe,
                            const CampaignRunOptions& options) {
  const CampaignLock lock(plan.out_dir, options.only);
  writeCampaignPlan(plan, options.only);
  const CampaignOutcome outcome = runCampaign(plan, exe, options);
  for (const CampaignRunStatus& s : outcome.runs) {
    if (s.skipped || s.exit_code == 0) continue;
    if (s.exit_code < 0) {
      std::fprintf(options.out, "%s: not flown (interrupted)\n", s.name.c_str());
    } else {
      std::fprintf(options.out, "%s: no results (exit %d), log %s\n", s.name.c_str(), s.exit_code,
                   s.log_file.c_str());
    }
  }
  std::fprintf(options.out,
               "campaign %s: %zu runs: %d flown (%d failed), %d complete already, %.1f s wall%s; "
               "run list %s/runs.csv\n",
               plan.spec.name.c_str(), outcome.runs.size(), outcome.flown, outcome.failed,
               outcome.skipped, outcome.wall_s,
               outcome.interrupted ? ", INTERRUPTED (rerun to fly the rest)" : "",
               plan.out_dir.c_str());
  std::fflush(options.out);
  return outcome;
}

}  // namespace rvio::sim
