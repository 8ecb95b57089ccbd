// A campaign on a Slurm cluster (docs/cluster.md): one job-array task per run of the campaign
// (its runs.csv index, `radvio campaign FILE --only $SLURM_ARRAY_TASK_ID`), then a merge job that
// depends on the array (afterany). The run folders live in the campaign folder on a filesystem
// every node sees; a task that is killed, preempted or hits its time limit leaves its run folder
// without `complete`, which the status reports as failed and a resubmission re-flies.
//
//   SlurmTask task{file, out_dir, radvio, {"--seeds", "3"}, cwd};
//   checkSlurmSubmission(plan, options);                 // sbatch, partition, folder: or throws
//   std::string array = slurmArrayScript(plan.spec.name, task, options, indices);
//   std::string id = submitSlurmJob(array_path, {});    // sbatch --parsable, no shell
//   std::vector<SlurmRunState> s = slurmRunStates(plan, fingerprint, parseSqueue(text));
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rvio/sim/harness/campaign.h"

namespace rvio::sim {

/// How the jobs are submitted (the sbatch options of `radvio campaign --executor slurm`).
struct SlurmOptions {
  std::string partition;                 ///< "" = the cluster's default partition
  int max_parallel = 0;                  ///< the array's %N throttle; 0 = none
  std::optional<int> time_limit_min;     ///< --time per task (the merge gets the same)
  std::vector<std::string> sbatch_args;  ///< extra #SBATCH options, each "--name=value"
};

/// What each array task and the merge job run: `radvio campaign FILE --out DIR ...`.
struct SlurmTask {
  std::string campaign_file;      ///< absolute
  std::string out_dir;            ///< absolute: the campaign folder on the shared filesystem
  std::string radvio;             ///< absolute path of the program
  std::vector<std::string> args;  ///< passed to every task after --only (--seeds N, --figures...)
  std::string work_dir;           ///< the jobs' working folder (#SBATCH --chdir)
};

/// The --array value of `indices` (ascending, distinct): ranges joined, e.g. "0-5" or "1,4,7-9",
/// then "%N" when max_parallel > 0.
std::string slurmArraySpec(const std::vector<int>& indices, int max_parallel);

/// The sbatch script of the array: #SBATCH lines (job name, array, per-task output and error
/// into out_dir/logs/ with %A_%a, chdir, one task of one CPU, partition, time, the extra
/// options), then `exec radvio campaign FILE --out DIR --only $SLURM_ARRAY_TASK_ID ARGS`.
std::string slurmArrayScript(const std::string& campaign_name,
                             const SlurmTask& task,
                             const SlurmOptions& options,
                             const std::vector<int>& indices);
/// The merge job's script: `radvio campaign FILE --out DIR --merge ARGS`, output into logs/.
/// Its dependency is given on the sbatch command line (the array's id is known only then).
std::string slurmMergeScript(const std::string& campaign_name,
                             const SlurmTask& task,
                             const SlurmOptions& options);

/// Throws std::runtime_error with one line naming what is wrong before anything is submitted:
/// an extra sbatch option that is not "--name[=value]"; `sbatch` not on PATH, a partition that
/// sinfo does not know (unless `dry_run`); an unwritable campaign folder; a campaign folder whose
/// runs.csv lists another campaign's runs.
void checkSlurmSubmission(const CampaignPlan& plan, const SlurmOptions& options, bool dry_run);

/// `sbatch --parsable EXTRA... SCRIPT` (through rvio::process, no shell): the job id. Throws
/// std::runtime_error with sbatch's message when it fails.
std::string submitSlurmJob(const std::string& script, const std::vector<std::string>& extra);

/// One submission recorded in out_dir/slurm/jobs.csv (kind,job_id,array).
struct SlurmJobRecord {
  std::string kind;  ///< "array" or "merge"
  std::string job_id;
  std::string array;  ///< the --array value ("" for the merge)
};
std::vector<SlurmJobRecord> readSlurmJobs(const std::string& out_dir);
void appendSlurmJob(const std::string& out_dir, const SlurmJobRecord& record);

/// The queue state per array index of `squeue -h -r -j IDS -o '%K %T'` output ("3 RUNNING"):
/// "pending" or "running" (running, completing, configuring, suspended...). Lines without an
/// index (N/A) are ignored.
std::map<int, std::string> parseSqueue(const std::string& text);

/// Where a run of the campaign stands.
enum class SlurmRunState { kDone, kRunning, kPending, kFailed, kMissing };
const char* slurmRunStateName(SlurmRunState state);

/// Per run of `plan`: done (runComplete), else the queue's pending/running, else failed (it
/// started, its run folder or its DIR/configs/<run>.yaml exists, but has no matching marker
/// DIR/complete/<run>: killed, timed out, crashed) or missing (neither exists).
std::vector<SlurmRunState> slurmRunStates(const CampaignPlan& plan,
                                          const std::string& fingerprint,
                                          const std::map<int, std::string>& queue);

/// The queue of the recorded array jobs of out_dir (squeue); empty when none is recorded or the
/// jobs have left the queue. `note` says why the queue could not be read (no squeue, an error).
std::map<int, std::string> queryRecordedQueue(const std::string& out_dir, std::string& note);

}  // namespace rvio::sim
