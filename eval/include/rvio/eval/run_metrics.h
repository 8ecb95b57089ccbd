// The metrics of one run (one scenario flown once, several estimator configurations) and their
// metrics.json form. Field names are those of issue 7 §3; an absent/uncomputable value is null.
//
// metrics.json:
//   { "scenario": "forest1", "length_m": 190.2, "duration_s": 61.5, "real_time_factor": 1.4,
//     "drift_variant": "final" | "return_to_start",   // which drift the results table shows
//     "configurations": {
//       "radvio": { "status": "ok" | "failed", "reason": "..." (when failed),
//                   "ape_m", "rpe10_m", "rpe10_all_pairs_m", "drift_cm_per_m",
//                   "return_to_start_cm_per_m", "ms_per_image", "ms_per_radar_scan",
//                   "ape": {stats}, "rpe10": {stats}, "rpe10_all_pairs": {stats},
//                   "rejected": {"imu_duplicate": 3, "images_black": 40, ...} }, ... },
//     "faults": {"camera_blackout_images": 40, "dropped_imu": 12, ...} }   // when faults were injected
// "rejected": the estimator's cumulative rejection counters (rvio::estimator::Health), all of them
// (zeros included) when the configuration reported them; "faults": what the harness's fault
// injector did to the stream (rvio/sim/faults.h). Both optional: absent in older files.
//   {stats} = { "rmse", "mean", "median", "std", "min", "max", "sse", "count" }
//
// Every key above is written; the reader (runMetricsFromJson) rejects a file that lacks one of
// status, ape_m, rpe10_m, rpe10_all_pairs_m, drift_cm_per_m, return_to_start_cm_per_m,
// ms_per_image, ms_per_radar_scan (per configuration) or scenario, length_m, duration_s,
// real_time_factor, configurations, so a table is never scored from a silently missing value.
// An explicit null is "cannot be computed" (RPE on a path under 20 m, ms_per_image of a
// configuration without camera).
//
// All metrics compare each estimated pose with the ground truth at its stamp (association.h).
// ape_m, rpe10_m, rpe10_all_pairs_m are RMSEs: APE after origin alignment; RPE over 10 m,
// consecutive segments and all pairs, both with pairs from the estimate (evo's default for both:
// `-d 10 -u m` and `-d 10 -u m --all_pairs`, without --pairs_from_reference; rpe.h). A failed
// configuration keeps whatever metrics could still be computed (for diagnosis); the results table
// shows × for it regardless.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rvio/eval/association.h"
#include "rvio/eval/error_stats.h"
#include "rvio/eval/failure.h"
#include "rvio/eval/json_io.h"
#include "rvio/eval/trajectory.h"

namespace rvio::eval {

struct ConfigurationMetrics {
  std::string name;  ///< rio, vio, radvio, rrxio (or any label)
  bool failed = false;
  std::string failure_reason;
  std::optional<double> ape_m, rpe10_m, rpe10_all_pairs_m, drift_cm_per_m, return_to_start_cm_per_m,
      ms_per_image, ms_per_radar_scan;
  std::optional<ErrorStats> ape, rpe10, rpe10_all_pairs;
  std::map<std::string, int64_t> rejected;  ///< the estimator's rejection counters by name
};

struct RunMetrics {
  std::string scenario;
  std::optional<double> length_m, duration_s, real_time_factor;
  std::string drift_variant = "final";  ///< or "return_to_start" (fog loops, the paper's protocol)
  std::vector<ConfigurationMetrics> configurations;
  std::map<std::string, int64_t> faults;  ///< injected faults by name (empty: none)

  const ConfigurationMetrics* find(const std::string& name) const;
};

struct EvaluationOptions {
  AssociationOptions association;
  double rpe_delta_m = 10.0;
  double rpe_delta_tolerance = 0.1;
  DivergenceBounds bounds;
  /// Ground-truth path length; default: pathLength(reference). A run passes the length of the
  /// noise-free simulated states so that sampling does not change it.
  std::optional<double> path_length_m;
};

/// Scores `estimate` against `reference` (the whole ground truth). Never throws for a bad estimate:
/// it is classified as failed (see failure.h). Throws std::invalid_argument if the reference is
/// empty or not increasing in time, or an estimate stamp has no ground truth (outside it or in a
/// gap longer than options.association.max_gap_ns, association.h).
ConfigurationMetrics evaluateConfiguration(const std::string& name,
                                           const Trajectory& reference,
                                           const Trajectory& estimate,
                                           const EvaluationOptions& options = {},
                                           bool estimator_reported_divergence = false);

nlohmann::ordered_json toJson(const RunMetrics& metrics);
/// Throws JsonError "source: 'key' what" on a missing or mistyped field.
RunMetrics runMetricsFromJson(const nlohmann::ordered_json& json, const std::string& source);

/// Writes/reads metrics.json (json_io.h: dumpJson, parseJson); errors name the path, and for a
/// bad field the key. The file is written to a temporary name and renamed (atomic_file.h), so a
/// reader sees the old file or the whole new one.
void writeRunMetrics(const std::string& path, const RunMetrics& metrics);
RunMetrics readRunMetrics(const std::string& path);

}  // namespace rvio::eval
