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

}  // namespace rvio::tools
