// The Monte Carlo options that `radvio campaign`, `suite` and `sweep` share (defined in
// cmd_campaign.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "command.h"
#include "rvio/sim/harness/campaign.h"

namespace rvio::tools {

/// Declares --seeds N and --seed-base S on `cmd`; `what` ends their help.
void addMonteCarloOptions(CLI::App& cmd, std::optional<uint64_t>& seeds,
                          std::optional<uint64_t>& seed_base, const std::string& what);

/// Applies --seeds / --seed-base to `spec`; throws UsageError for --seed-base without seeds or a
/// seed range past 2^64 - 1.
void applySeedOptions(sim::CampaignSpec& spec, const std::optional<uint64_t>& seeds,
                      const std::optional<uint64_t>& seed_base);

/// Merges the runs of `plan` (eval::mergeCampaign, radvio the reference when flown), writes
/// campaign.md, campaign.csv, campaign.json and figures/ into the plan's folder and prints the
/// table. Returns the results (for --check).
eval::CampaignResults mergeCampaignRuns(const sim::CampaignPlan& plan);

/// Checks the scenarios' expected outcomes on a campaign's results (sim::checkCampaignExpectations)
/// and prints one "expected outcome not met: ..." line per violation; returns their number.
int printCampaignViolations(const sim::CampaignPlan& plan, const eval::CampaignResults& results);

}  // namespace rvio::tools
