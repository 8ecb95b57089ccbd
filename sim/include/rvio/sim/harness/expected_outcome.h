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
// Keys per configuration: status (ok | failed | any), ape_max_m, rpe10_max_m,
// drift_max_cm_per_m, return_to_start_max_cm_per_m (bounds only with status ok). These hold for
// one run, and for every run of a campaign.
//
// Over a campaign's seeds (checkCampaignExpectations; a single run's check ignores them):
//     vio:    {failure_rate_min: 0.8}                   # at least 80 % of the runs fail
//     radvio: {failure_rate_max: 0, ape_mean_max_m: 0.4, rpe10_p90_max_m: 0.2}
//   failure_rate_min, failure_rate_max: bounds on k/N, in [0, 1];
//   <metric>_<statistic>_max_<unit>: a bound on a statistic of a metric over the runs that did not
//   fail, metric ape (m), rpe10 (m), drift (cm_per_m), return_to_start (cm_per_m); statistic mean,
//   median, p90, p95 (quantiles by linear interpolation, eval/statistics.h).
// status is required unless a configuration has one of these campaign keys (then it defaults
// to any). Contradictions are refused: failure_rate_min above failure_rate_max, above 0 with
// status ok, failure_rate_max below 1 with status failed, a metric bound with status failed.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rvio/config/yaml_config.h"
#include "rvio/eval/campaign_results.h"
#include "rvio/eval/run_metrics.h"

namespace rvio::sim {

/// A bound on a statistic of a metric over a campaign's seeds, e.g. ape_mean_max_m: 0.4.
struct StatisticBound {
  std::string key;        ///< the scenario file's key, e.g. "ape_mean_max_m"
  std::string metric;     ///< an eval::campaignMetrics() key, e.g. "ape_m"
  std::string statistic;  ///< mean | median | p90 | p95
  double max = 0.0;
};

struct ConfigurationExpectation {
  std::string status = "any";  ///< ok | failed | any
  std::optional<double> ape_max_m, rpe10_max_m, drift_max_cm_per_m, return_to_start_max_cm_per_m;
  // over a campaign's seeds
  std::optional<double> failure_rate_min, failure_rate_max;
  std::vector<StatisticBound> statistic_bounds;
  bool hasCampaignBounds() const {
    return failure_rate_min || failure_rate_max || !statistic_bounds.empty();
  }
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

/// What in a campaign breaks its scenarios' expectations (by scenario name; a scenario without
/// an entry is not checked, every variant of one is held to it), one line per violation, each
/// starting with the scenario (and variant): "forest1: radvio: failure rate 2/5 = 0.40 > 0.00",
/// "forest1: radvio: APE mean 0.512 m > 0.400 m", "forest1 (speed_mps=4): vio: seed 7 (run 3):
/// expected to work, but it failed: ...". The single-run keys (status and the *_max_ bounds) are
/// checked on every run; the campaign keys on the statistics. A configuration expected but not
/// in the campaign, and runs missing from it, are violations too.
std::vector<std::string> checkCampaignExpectations(
    const eval::CampaignResults& results,
    const std::map<std::string, ExpectedOutcome>& expected_by_scenario);

}  // namespace rvio::sim
