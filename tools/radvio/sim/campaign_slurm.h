// `radvio campaign` on a Slurm cluster (docs/cluster.md): --executor slurm submits the campaign as
// a job array plus a dependent merge job, --status says where each run stands, --resume
// resubmits the failed and missing runs, --merge merges what the runs left (the merge job).
// Defined in cmd_campaign_slurm.cpp; cmd_campaign.cpp declares the options and makes one call.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "rvio/sim/harness/campaign.h"

namespace rvio::tools {

struct SlurmCommandArgs {
  std::string executor = "local";
  std::string partition;
  std::optional<int> max_parallel, time_limit_min;
  std::vector<std::string> sbatch_args;
  bool dry_run = false, status = false, resume = false, merge = false;

  /// True when any of these options is given (the command is then not a local flight, or a
  /// usage error for a Slurm option without --executor slurm).
  bool active() const {
    return executor == "slurm" || status || merge || dry_run || resume || !partition.empty() ||
           max_parallel || time_limit_min || !sbatch_args.empty();
  }
};

/// Declares --executor, --partition, --max-parallel, --time-limit, --sbatch-arg, --dry-run,
/// --status, --resume and --merge on `cmd`.
void addSlurmOptions(CLI::App& cmd, SlurmCommandArgs& args);

/// Runs what `args` asks for (args.active()) on the planned campaign of `file`; `options` are the
/// local runner's (their run arguments make the completion fingerprint); `check` (--check): the
/// merge checks the expected outcomes and exits 3 when one is not met. Throws UsageError for
/// options that do not go together, std::runtime_error (exit 1) for bad input, each before
/// anything is submitted.
int runCampaignOnSlurm(const std::string& file,
                       const sim::CampaignPlan& plan,
                       const sim::CampaignRunOptions& options,
                       const SlurmCommandArgs& args,
                       bool check);

}  // namespace rvio::tools
