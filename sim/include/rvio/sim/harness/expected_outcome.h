// The `expected:` section of a scenario file: the outcome the regression tests hold each
// configuration to (SPEC §4, the paper's pattern).
//
//   expected:
//     drift_variant: return_to_start                # the table's drift (default final; fog loops)
//     rio:    {status: failed}                      # must be classified as failed
//     vio:    {status: ok, rpe10_max_m: 1.5}        # must work, RPE@10 m at most 1.5 m
//     radvio: {status: ok, ape_max_m: 3, rpe10_max_m: 1.0, drift_max_cm_per_m: 3}
//     rrxio:  {status: any}                         # not held to anything
//
// Keys per configuration: status (ok | failed | any, required), ape_max_m, rpe10_max_m,
// drift_max_cm_per_m, return_to_start_max_cm_per_m (bounds only with status ok).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rvio/config/yaml_config.h"
#include "rvio/eval/run_metrics.h"

namespace rvio::sim {

struct ConfigurationExpectation {
  std::string status = "any";  ///< ok | failed | any
  std::optional<double> ape_max_m, rpe10_max_m, drift_max_cm_per_m, return_to_start_max_cm_per_m;
};

struct ExpectedOutcome {
  std::map<std::string, ConfigurationExpectation> configurations;  ///< by configuration name
  std::string drift_variant = "final";  ///< or "return_to_start": which drift the table shows
  bool empty() const { return configurations.empty(); }
};

/// Reads the section (absent: nothing expected); configuration names must be known
/// (configuration_run.h); every problem goes to the reader's diagnostics.
void readExpectedOutcome(config::MapReader& section, ExpectedOutcome& out);
/// Reads only the `expected:` section of a scenario file (other keys are left to the scenario
/// loader). Throws config::ConfigError listing every problem.
ExpectedOutcome loadExpectedOutcome(const std::string& scenario_path);

/// What in `metrics` breaks the expectation, one line per violation ("radvio: RPE 1.8 m > 1.0 m");
/// empty when it holds. A configuration expected but not run is a violation.
std::vector<std::string> checkExpectedOutcome(const ExpectedOutcome& expected,
                                              const eval::RunMetrics& metrics);

}  // namespace rvio::sim
