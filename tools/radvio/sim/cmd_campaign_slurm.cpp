// `radvio campaign --executor slurm | --status | --resume | --merge` (campaign_slurm.h,
// docs/cluster.md). Not a command of its own: cmd_campaign.cpp hands these over.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "campaign_options.h"
#include "campaign_slurm.h"
#include "option_checks.h"
#include "rvio/process/process.h"
#include "rvio/sim/harness/slurm_executor.h"

namespace rvio::tools {

namespace {

namespace fs = std::filesystem;

void writeScript(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  {
    std::ofstream out(path + ".tmp");
    out << text;
    if (!out.flush()) throw std::runtime_error(path + ": cannot be written");
  }
  fs::rename(path + ".tmp", path);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
}

std::vector<int> indicesIn(const std::vector<sim::SlurmRunState>& states,
                           std::initializer_list<sim::SlurmRunState> wanted) {
  std::vector<int> out;
  for (size_t i = 0; i < states.size(); ++i) {
    for (sim::SlurmRunState w : wanted) {
      if (states[i] == w) out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

std::string fingerprintOf(const sim::CampaignRunOptions& options) {
  return sim::campaignFingerprint(process::selfExecutable("radvio"), options.run_args);
}

// The program the scripts call: `radvio` beside this radvio-sim when it is there.
std::string radvioProgram() {
  const fs::path self = process::selfExecutable("radvio");
  const fs::path radvio = self.parent_path() / "radvio";
  return fs::exists(radvio) ? radvio.string() : self.string();
}

// What every task must be given besides --only K for its plan and fingerprint to be this one's.
std::vector<std::string> taskArgs(const sim::CampaignPlan& plan,
                                  const sim::CampaignRunOptions& options) {
  std::vector<std::string> args;
  if (plan.spec.seeds) {
    args.insert(args.end(),
                {"--seeds",
                 std::to_string(*plan.spec.seeds),
                 "--seed-base",
                 std::to_string(plan.spec.seed_base)});
  }
  bool figures = true;
  for (const std::string& a : options.run_args) figures = figures && a != "--no-figures";
  if (figures) args.push_back("--figures");
  if (options.force) args.push_back("--force");
  return args;
}

int printStatus(const std::string& file,
                const sim::CampaignPlan& plan,
                const sim::CampaignRunOptions& options) {
  std::string note;
  const auto queue = sim::queryRecordedQueue(plan.out_dir, note);
  const auto states = sim::slurmRunStates(plan, fingerprintOf(options), queue);
  using S = sim::SlurmRunState;
  std::printf(
      "campaign %s: %zu runs: %zu done, %zu running, %zu pending, %zu failed, %zu missing\n",
      plan.spec.name.c_str(),
      plan.runs.size(),
      indicesIn(states, {S::kDone}).size(),
      indicesIn(states, {S::kRunning}).size(),
      indicesIn(states, {S::kPending}).size(),
      indicesIn(states, {S::kFailed}).size(),
      indicesIn(states, {S::kMissing}).size());
  const std::pair<S, const char*> explained[] = {
      {S::kRunning, ""},
      {S::kPending, ""},
      {S::kFailed, " (started, not complete: killed, timed out or crashed; see logs/)"},
      {S::kMissing, " (never started, not queued)"}};
  for (const auto& [state, why] : explained) {
    const std::vector<int> idx = indicesIn(states, {state});
    if (!idx.empty()) {
      std::printf(
          "%s: %s%s\n", sim::slurmRunStateName(state), sim::slurmArraySpec(idx, 0).c_str(), why);
    }
  }
  std::string jobs;
  for (const sim::SlurmJobRecord& r : sim::readSlurmJobs(plan.out_dir)) {
    jobs += (jobs.empty() ? "" : ", ") + r.kind + " " + r.job_id +
            (r.array.empty() ? "" : " (" + r.array + ")");
  }
  if (!jobs.empty()) std::printf("slurm jobs: %s\n", jobs.c_str());
  if (!note.empty()) std::printf("note: %s\n", note.c_str());
  if (!indicesIn(states, {S::kFailed, S::kMissing}).empty()) {
    std::printf("resubmit them: radvio campaign %s --out %s --executor slurm --resume\n",
                file.c_str(),
                plan.out_dir.c_str());
  }
  return 0;
}

int mergeOnly(const sim::CampaignPlan& plan, const sim::CampaignRunOptions& options, bool check) {
  const eval::CampaignResults results = mergeCampaignRuns(plan);
  if (check) {
    const int violations = printCampaignViolations(plan, results);
    std::printf("campaign %s: %d expectations not met\n", plan.spec.name.c_str(), violations);
    if (violations > 0) return 3;
  }
  const std::string fingerprint = fingerprintOf(options);
  std::vector<int> absent;
  for (const sim::CampaignRunSpec& run : plan.runs) {
    if (!sim::runComplete(plan.out_dir, run, fingerprint)) absent.push_back(run.index);
  }
  if (absent.empty()) return 0;
  std::printf(
      "merge: %zu of %zu runs have no results (%s): radvio campaign ... --status, then "
      "--executor slurm --resume\n",
      absent.size(),
      plan.runs.size(),
      sim::slurmArraySpec(absent, 0).c_str());
  return 1;
}

int submit(const std::string& file,
           const sim::CampaignPlan& given,
           const sim::CampaignRunOptions& options,
           const SlurmCommandArgs& args,
           bool check) {
  // the nodes see absolute paths only: plan the campaign in its absolute folder
  sim::CampaignPlan plan = given;
  const std::string out_dir = fs::absolute(given.out_dir).lexically_normal().string();
  if (out_dir != given.out_dir) {
    sim::CampaignSpec spec = given.spec;
    spec.out = out_dir;
    plan = sim::planCampaign(spec);
  }
  sim::SlurmOptions so;
  so.partition = args.partition;
  so.max_parallel = args.max_parallel.value_or(0);
  so.time_limit_min = args.time_limit_min;
  so.sbatch_args = args.sbatch_args;
  sim::checkSlurmSubmission(plan, so, args.dry_run);

  std::vector<int> indices;
  if (args.resume) {
    std::string note;
    const auto queue = sim::queryRecordedQueue(plan.out_dir, note);
    if (!note.empty()) throw std::runtime_error("--resume: " + note);
    indices = indicesIn(sim::slurmRunStates(plan, fingerprintOf(options), queue),
                        {sim::SlurmRunState::kFailed, sim::SlurmRunState::kMissing});
    if (indices.empty()) {
      std::printf("campaign %s: no run is failed or missing; nothing resubmitted (--status)\n",
                  plan.spec.name.c_str());
      return 0;
    }
  } else {
    for (const sim::CampaignRunSpec& r : plan.runs) indices.push_back(r.index);
  }
  {
    const sim::CampaignLock lock(plan.out_dir);  // refused while a local campaign flies here
    sim::writeCampaignPlan(plan);
  }  // released before submitting: the tasks take it shared
  fs::create_directories(fs::path(plan.out_dir) / "logs");

  const sim::SlurmTask task{fs::absolute(file).lexically_normal().string(),
                            plan.out_dir,
                            radvioProgram(),
                            taskArgs(plan, options),
                            fs::current_path().string()};
  const std::string dir = (fs::path(plan.out_dir) / "slurm").string();
  const std::string array_script = dir + "/array.sbatch", merge_script = dir + "/merge.sbatch";
  writeScript(array_script, sim::slurmArrayScript(plan.spec.name, task, so, indices));
  sim::SlurmTask merge_task = task;
  if (check) merge_task.args.push_back("--check");  // the merge job exits 3 when not met
  writeScript(merge_script, sim::slurmMergeScript(plan.spec.name, merge_task, so));
  const std::string spec = sim::slurmArraySpec(indices, so.max_parallel);
  std::printf("campaign %s: %zu of %zu runs as a Slurm array (--array=%s) -> %s\n",
              plan.spec.name.c_str(),
              indices.size(),
              plan.runs.size(),
              spec.c_str(),
              plan.out_dir.c_str());
  std::printf("scripts: %s, %s\n", array_script.c_str(), merge_script.c_str());
  if (args.dry_run) {
    std::printf(
        "dry run, nothing submitted; to submit:\n  sbatch --parsable %s\n  sbatch "
        "--parsable --dependency=afterany:<array job id> %s\n",
        array_script.c_str(),
        merge_script.c_str());
    return 0;
  }
  const std::string array_id = sim::submitSlurmJob(array_script, {});
  sim::appendSlurmJob(plan.out_dir, {"array", array_id, spec});
  std::string merge_id;
  try {
    merge_id = sim::submitSlurmJob(merge_script, {"--dependency=afterany:" + array_id});
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + " (the array job " + array_id +
                             " is submitted; merge later with radvio campaign " + file +
                             " --merge)");
  }
  sim::appendSlurmJob(plan.out_dir, {"merge", merge_id, ""});
  std::printf("submitted: array job %s, merge job %s (afterany:%s); recorded in %s/jobs.csv\n",
              array_id.c_str(),
              merge_id.c_str(),
              array_id.c_str(),
              dir.c_str());
  std::printf("follow: squeue -j %s,%s   radvio campaign %s --out %s --status\n",
              array_id.c_str(),
              merge_id.c_str(),
              file.c_str(),
              plan.out_dir.c_str());
  std::printf("task logs: %s/logs/slurm-%s_<index>.out; merged: %s/campaign.md\n",
              plan.out_dir.c_str(),
              array_id.c_str(),
              plan.out_dir.c_str());
  return 0;
}

}  // namespace

void addSlurmOptions(CLI::App& cmd, SlurmCommandArgs& a) {
  cmd.add_option("--executor",
                 a.executor,
                 "local: fly the runs here (--jobs at a time); slurm: submit them as a\n"
                 "Slurm job array plus a dependent merge job (docs/cluster.md)")
      ->type_name("local|slurm")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  cmd.add_option("--partition", a.partition, "slurm: the partition (default: the cluster's)")
      ->type_name("P");
  cmd.add_option("--max-parallel", a.max_parallel, "slurm: at most N tasks at once (--array=...%N)")
      ->type_name("N")
      ->check(integerIn(1, 100000));
  cmd.add_option("--time-limit", a.time_limit_min, "slurm: each task's time limit, minutes")
      ->type_name("MIN")
      ->check(integerIn(1, 525600));
  cmd.add_option("--sbatch-arg",
                 a.sbatch_args,
                 "slurm: one more #SBATCH option, e.g. --sbatch-arg=--mem=4G (repeatable)")
      ->type_name("ARG")
      ->allow_extra_args(false);
  cmd.add_flag("--dry-run", a.dry_run, "slurm: write the scripts and print them, submit nothing");
  cmd.add_flag("--status",
               a.status,
               "print done/running/pending/failed/missing runs (run folders and squeue)");
  cmd.add_flag("--resume", a.resume, "slurm: resubmit only the failed and missing runs");
  cmd.add_flag("--merge", a.merge, "merge the runs' results only, fly nothing (the merge job)");
}

int runCampaignOnSlurm(const std::string& file,
                       const sim::CampaignPlan& plan,
                       const sim::CampaignRunOptions& options,
                       const SlurmCommandArgs& args,
                       bool check) {
  const bool slurm = args.executor == "slurm";
  if (!slurm) {
    const std::pair<bool, const char*> slurm_only[] = {
        {args.dry_run, "--dry-run"},
        {args.resume, "--resume"},
        {!args.partition.empty(), "--partition"},
        {args.max_parallel.has_value(), "--max-parallel"},
        {args.time_limit_min.has_value(), "--time-limit"},
        {!args.sbatch_args.empty(), "--sbatch-arg"}};
    for (const auto& [given, name] : slurm_only) {
      if (given) throw UsageError(std::string(name) + " needs --executor slurm");
    }
  }
  if (options.only && (slurm || args.status || args.merge)) {
    throw UsageError(
        "--only K flies one run here; it does not go with --executor slurm, "
        "--status or --merge");
  }
  if (args.merge && (args.status || slurm)) {
    throw UsageError("--merge merges here; it does not go with --status or --executor slurm");
  }
  if (args.status) return printStatus(file, plan, options);
  if (args.merge) return mergeOnly(plan, options, check);
  return submit(file, plan, options, args, check);
}

}  // namespace rvio::tools
