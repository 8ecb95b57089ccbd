// The Slurm executor of a campaign: the sbatch scripts, the checks before submitting, sbatch and
// squeue through rvio::process (no shell), the job record and the per-run state.
#include "rvio/sim/harness/slurm_executor.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rvio/process/process.h"

namespace rvio::sim {

namespace {

namespace fs = std::filesystem;

// A word for bash: single-quoted unless it is plainly safe.
std::string shellWord(const std::string& s) {
  const bool safe = !s.empty() && s.find_first_not_of(
                                      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOP"
                                      "QRSTUVWXYZ0123456789_-./=:,%+@") == std::string::npos;
  if (safe) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / program;
    if (::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p)) return true;
  }
  return false;
}

std::string header(const std::string& job_name, const std::string& what) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# written by `radvio campaign --executor slurm` (docs/cluster.md): " << what << "\n"
    << "#SBATCH --job-name=" << job_name << "\n";
  return s.str();
}

std::string common(const SlurmTask& task, const SlurmOptions& options) {
  std::ostringstream s;
  s << "#SBATCH --chdir=" << task.work_dir << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (options.time_limit_min) s << "#SBATCH --time=" << *options.time_limit_min << "\n";
  for (const std::string& a : options.sbatch_args) s << "#SBATCH " << a << "\n";
  return s.str();
}

std::string command(const SlurmTask& task, const std::string& what) {
  std::string s = "exec " + shellWord(task.radvio) + " campaign " + shellWord(task.campaign_file) +
                  " --out " + shellWord(task.out_dir) + " " + what;
  for (const std::string& a : task.args) s += " " + shellWord(a);
  return s + "\n";
}

std::string jobsFile(const std::string& out_dir) {
  return (fs::path(out_dir) / "slurm" / "jobs.csv").string();
}

}  // namespace

std::string slurmArraySpec(const std::vector<int>& indices, int max_parallel) {
  std::string s;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    s += (s.empty() ? "" : ",") + std::to_string(indices[i]);
    if (j > i) s += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  if (max_parallel > 0) s += "%" + std::to_string(max_parallel);
  return s;
}

std::string slurmArrayScript(const std::string& campaign_name,
                             const SlurmTask& task,
                             const SlurmOptions& options,
                             const std::vector<int>& indices) {
  const std::string logs = (fs::path(task.out_dir) / "logs").string();
  std::ostringstream s;
  s << header("rvio-" + campaign_name,
              "one array task per run of the campaign, its index that of runs.csv")
    << "#SBATCH --array=" << slurmArraySpec(indices, options.max_parallel) << "\n"
    << "#SBATCH --output=" << logs << "/slurm-%A_%a.out\n"
    << "#SBATCH --error=" << logs << "/slurm-%A_%a.err\n"
    << common(task, options) << "set -eu\n"
    << command(task, "--only \"$SLURM_ARRAY_TASK_ID\"");
  return s.str();
}

std::string slurmMergeScript(const std::string& campaign_name,
                             const SlurmTask& task,
                             const SlurmOptions& options) {
  const std::string logs = (fs::path(task.out_dir) / "logs").string();
  std::ostringstream s;
  s << header("rvio-" + campaign_name + "-merge",
              "the merge of the campaign's runs (campaign.md, .csv, .json), after the array")
    << "#SBATCH --output=" << logs << "/slurm-merge-%j.out\n"
    << "#SBATCH --error=" << logs << "/slurm-merge-%j.err\n"
    << common(task, options) << "set -eu\n"
    << command(task, "--merge");
  return s.str();
}

void checkSlurmSubmission(const CampaignPlan& plan, const SlurmOptions& options, bool dry_run) {
  for (const std::string& a : options.sbatch_args) {
    if (a.size() < 2 || a[0] != '-' || a.find_first_of(" \t\n") != std::string::npos) {
      throw std::runtime_error("--sbatch-arg '" + a +
                               "': give one sbatch option with its value, e.g. "
                               "--sbatch-arg=--mem=4G");
    }
  }
  if (!dry_run) {
    if (!onPath("sbatch")) {
      throw std::runtime_error(
          "sbatch is not on PATH: run on a Slurm login node, or use "
          "--dry-run to write the scripts only");
    }
    if (!options.partition.empty()) {
      const process::ProcessResult r =
          process::runProcess({"sinfo", "-h", "-p", options.partition, "-o", "%P"});
      if (r.exit_code != 0) {
        throw std::runtime_error("sinfo -h -p " + options.partition + " failed (exit " +
                                 std::to_string(r.exit_code) + "): " + firstLine(r.output));
      }
      if (firstLine(r.output).empty()) {
        throw std::runtime_error("--partition " + options.partition +
                                 ": no such partition on this cluster (sinfo -s lists them)");
      }
    }
  }
  // the folder: creatable and writable
  std::error_code ec;
  fs::create_directories(plan.out_dir, ec);
  const std::string probe =
      (fs::path(plan.out_dir) / (".write-test." + std::to_string(::getpid()))).string();
  if (ec || !std::ofstream(probe).good()) {
    throw std::runtime_error(plan.out_dir + ": the campaign folder cannot be written (" +
                             (ec ? ec.message() : std::string(std::strerror(errno))) +
                             "); give --out a writable folder on a filesystem the nodes share");
  }
  fs::remove(probe, ec);
  // another campaign's run list
  const std::string runs_csv = (fs::path(plan.out_dir) / "runs.csv").string();
  if (!fs::exists(runs_csv)) return;
  std::ifstream in(runs_csv);
  std::stringstream text;
  text << in.rdbuf();
  std::vector<CampaignRunSpec> existing;
  try {
    existing = parseRunsCsv(text.str(), runs_csv);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) +
                             " (this folder holds another campaign's run list; choose another "
                             "--out)");
  }
  bool same = existing.size() == plan.runs.size();
  for (size_t i = 0; same && i < existing.size(); ++i) {
    const CampaignRunSpec &a = existing[i], &b = plan.runs[i];
    same = a.scenario == b.scenario && a.variant == b.variant && a.seed == b.seed &&
           fs::path(a.run_dir).filename() == fs::path(b.run_dir).filename();
  }
  if (!same) {
    throw std::runtime_error(runs_csv + ": the folder holds another campaign's runs (" +
                             std::to_string(existing.size()) + " runs, not these " +
                             std::to_string(plan.runs.size()) + "); choose another --out");
  }
}

std::string submitSlurmJob(const std::string& script, const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.push_back(script);
  const process::ProcessResult r = process::runProcess(argv);
  // --parsable prints "id" or "id;cluster"; warnings may come before it (stderr is interleaved)
  std::string id;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    const std::string first = line.substr(0, line.find(';'));
    if (!first.empty() && first.find_first_not_of("0123456789") == std::string::npos) id = first;
  }
  if (r.exit_code != 0 || id.empty()) {
    throw std::runtime_error("sbatch " + script + " failed (exit " + std::to_string(r.exit_code) +
                             "): " + firstLine(r.output));
  }
  return id;
}

std::vector<SlurmJobRecord> readSlurmJobs(const std::string& out_dir) {
  std::vector<SlurmJobRecord> out;
  std::ifstream in(jobsFile(out_dir));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream s(line);
    SlurmJobRecord r;
    std::getline(s, r.kind, ',');
    std::getline(s, r.job_id, ',');
    std::getline(s, r.array);
    if (!r.job_id.empty()) out.push_back(r);
  }
  return out;
}

void appendSlurmJob(const std::string& out_dir, const SlurmJobRecord& record) {
  const std::string path = jobsFile(out_dir);
  fs::create_directories(fs::path(path).parent_path());
  const bool fresh = !fs::exists(path);
  std::ofstream out(path, std::ios::app);
  if (fresh) out << "kind,job_id,array\n";
  // the array value holds commas: it is the last field, read to the end of the line
  out << record.kind << "," << record.job_id << "," << record.array << "\n";
  if (!out.flush()) throw std::runtime_error(path + ": cannot be written");
}

std::map<int, std::string> parseSqueue(const std::string& text) {
  std::map<int, std::string> out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream f(line);
    std::string index, state;
    if (!(f >> index >> state)) continue;
    if (index.find_first_not_of("0123456789") != std::string::npos) continue;  // N/A
    const std::string s = state == "PENDING" ? "pending" : "running";
    auto [it, inserted] = out.emplace(std::stoi(index), s);
    if (!inserted && s == "running") it->second = s;  // two submissions of one index
  }
  return out;
}

const char* slurmRunStateName(SlurmRunState state) {
  switch (state) {
    case SlurmRunState::kDone:
      return "done";
    case SlurmRunState::kRunning:
      return "running";
    case SlurmRunState::kPending:
      return "pending";
    case SlurmRunState::kFailed:
      return "failed";
    case SlurmRunState::kMissing:
      return "missing";
  }
  return "?";
}

std::vector<SlurmRunState> slurmRunStates(const CampaignPlan& plan,
                                          const std::string& fingerprint,
                                          const std::map<int, std::string>& queue) {
  std::vector<SlurmRunState> out;
  for (const CampaignRunSpec& run : plan.runs) {
    const auto q = queue.find(run.index);
    if (runComplete(plan.out_dir, run, fingerprint)) {
      out.push_back(SlurmRunState::kDone);
    } else if (q != queue.end()) {
      out.push_back(q->second == "pending" ? SlurmRunState::kPending : SlurmRunState::kRunning);
    } else {
      // started (its config written, or its folder made by radvio run) but not complete
      const bool started = fs::exists(run.run_dir) || fs::exists(runConfigFile(plan.out_dir, run));
      out.push_back(started ? SlurmRunState::kFailed : SlurmRunState::kMissing);
    }
  }
  return out;
}

std::map<int, std::string> queryRecordedQueue(const std::string& out_dir, std::string& note) {
  std::string ids;
  for (const SlurmJobRecord& r : readSlurmJobs(out_dir)) {
    if (r.kind == "array") ids += (ids.empty() ? "" : ",") + r.job_id;
  }
  if (ids.empty()) return {};
  if (!onPath("squeue")) {
    note = "squeue is not on PATH: the queue of jobs " + ids + " is unknown";
    return {};
  }
  const process::ProcessResult r =
      process::runProcess({"squeue", "-h", "-r", "-j", ids, "-o", "%K %T"});
  if (r.exit_code != 0) {
    // jobs purged from the controller's memory are no longer queued
    if (r.output.find("Invalid job id") != std::string::npos) return {};
    note = "squeue -j " + ids + " failed (exit " + std::to_string(r.exit_code) +
           "): " + firstLine(r.output);
    return {};
  }
  return parseSqueue(r.output);
}

}  // namespace rvio::sim
