// The results of a campaign (many runs: scenarios × variants × seeds, each run scoring every
// configuration on one sensor stream): per-run rows, statistics over the seeds per scenario ×
// variant × configuration, and paired comparisons of a reference configuration with each other
// one on the same runs. docs/campaigns.md ("Statistics and consistency") describes the files.
//
//   campaign.csv   one row per run × configuration, long form:
//                  index,scenario,variant,seed,configuration,status,ape_m,rpe10_m,
//                  drift_cm_per_m,return_to_start_cm_per_m,drift_variant,reason
//                  status: ok | failed | missing (the run is incomplete: no completion marker
//                  or no metrics.json; or it lacks this configuration); an empty cell is a value that cannot be computed.
//   campaign.md    the paper's table: per scenario (× variant) row, APE, RPE 10 m and drift per
//                  configuration as "mean ± std" over the runs that did not fail, failures as
//                  k/N; a cell is bold only where its 95 % CI lies below the CI of the next best.
//                  Then the failure rates with reasons, the CIs, and the paired comparisons.
//   campaign.json  everything: the rows, the statistics and the comparisons.
//   campaign_nees.csv  scenario,variant,configuration,t_s,runs,nees_pos,nees_att,nees_vel,
//                  lower,upper: the average NEES over the runs that did not fail, per 0.5 s, with
//                  the 95 % χ² band for that many runs (consistency.h); when runs wrote NEES.
//
// The statistics (statistics.h) are over the runs whose configuration has status ok and whose
// value can be computed; the failure rate is k/N over the runs that completed (ok or failed),
// missing runs are counted apart. The drift shown is the scenario's drift variant (the results
// table's rule): drift_cm_per_m, or return_to_start_cm_per_m for a "return_to_start" run; both
// are summarised.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rvio/eval/consistency.h"
#include "rvio/eval/statistics.h"

namespace rvio::eval {

struct CampaignRun {            // one row of the campaign's run list (runs.csv)
  int index = 0;                // 0..n-1, the `--only K` index
  std::string scenario;         // the scenario's name (results-table row)
  std::string variant;          // "" for suite/Monte Carlo; the sweep value label, e.g. "speed_mps=4"
  uint64_t seed = 0;            // the noise seed of this run
  std::string run_dir;          // the run folder, holding metrics.json (one entry per configuration)
};

/// One run × configuration (a row of campaign.csv).
struct CampaignRow {
  int index = 0;
  std::string scenario, variant;
  uint64_t seed = 0;
  std::string configuration;
  std::string status;  ///< "ok", "failed" or "missing"
  std::string reason;  ///< the failure reason, or why it is missing
  std::optional<double> ape_m, rpe10_m, drift_cm_per_m, return_to_start_cm_per_m;
  std::string drift_variant = "final";  ///< the run's drift_variant (metrics.json)
  std::string run_dir;
};

/// The metrics summarised over seeds, in this order: their keys in campaign.json and the CSV.
const std::vector<std::string>& campaignMetrics();  // ape_m, rpe10_m, drift_cm_per_m, return_to_start_cm_per_m

/// The value of metric `key` (one of campaignMetrics()) in a row; nullopt if it has none.
std::optional<double> campaignMetric(const CampaignRow& row, const std::string& key);

/// One scenario × variant × configuration over its seeds.
struct CampaignCell {
  std::string scenario, variant, configuration;
  std::string drift_variant = "final";  ///< of its runs (the table's drift column)
  int completed = 0;                    ///< N: runs with a result (ok or failed)
  int failed = 0;                       ///< k
  int missing = 0;                      ///< runs without a result for this configuration
  std::map<std::string, int> reasons;   ///< failure reason → count
  std::map<std::string, SampleSummary> metrics;  ///< by campaignMetrics() key; absent: no value
  /// The failure rate k/N; nullopt when no run completed.
  std::optional<double> failureRate() const;
  /// The summary of `key`, or nullptr.
  const SampleSummary* metric(const std::string& key) const;
};

/// The reference minus one other configuration on the same runs, for one metric.
struct CampaignComparison {
  std::string scenario, variant;
  std::string reference, other;
  std::string metric;              ///< a campaignMetrics() key
  PairedDifference difference;     ///< over the runs where both are ok with a value
  int only_reference_ok = 0;       ///< runs where the reference is ok and the other failed
  int only_other_ok = 0;           ///< runs where the other is ok and the reference failed
};

/// The average NEES over the runs of one scenario × variant × configuration whose configuration
/// did not fail, from each run's <config>_nees.csv (consistency.h).
struct CampaignNees {
  std::string scenario, variant, configuration;
  int runs = 0;                       ///< runs with a NEES file
  std::vector<AverageNees> over_time;  ///< 0.5 s bins
};

struct CampaignResults {
  std::string reference_configuration;
  std::vector<std::string> configurations;  ///< the paper's order (rio, vio, radvio, rrxio), then others
  std::vector<CampaignRow> rows;            ///< by run index, then configurations' order
  std::vector<CampaignCell> cells;          ///< by scenario (paper order), variant (first seen), configuration
  std::vector<CampaignComparison> comparisons;  ///< by scenario, variant, other, metric
  std::vector<CampaignNees> nees;           ///< cells' order; only where runs had NEES files

  const CampaignCell* find(const std::string& scenario, const std::string& variant,
                           const std::string& configuration) const;
};

// Reads every run's metrics.json (a missing/incomplete run is reported as status "missing": no
// metrics.json, or a manifest.txt that does not say the run finished, e.g. a run killed mid-way;
// docs/run-folders.md),
// computes the statistics and paired comparisons. Throws std::runtime_error naming the file on a
// malformed metrics.json.
CampaignResults mergeCampaign(const std::vector<CampaignRun>& runs,
                              const std::string& reference_configuration = "radvio");

/// The same from rows already read (mergeCampaign's second half; for tests and other sources).
CampaignResults campaignFromRows(std::vector<CampaignRow> rows,
                                 const std::string& reference_configuration = "radvio");

struct CampaignFiles {
  std::string markdown, csv, json;
  std::string nees_csv;  ///< empty: no run had NEES
};
CampaignFiles formatCampaignResults(const CampaignResults& results);

// Writes campaign.md, campaign.csv, campaign.json (and campaign_nees.csv) into out_dir (each to a temporary name, then renamed).
void writeCampaignResults(const CampaignResults& results, const std::string& out_dir);

}  // namespace rvio::eval
