// Failure classification: a failed configuration is a result (the table's ×), never a crash.
//
// A configuration fails, in this order of checks, when
//   1. the estimator reported itself diverged;
//   2. it produced no pose (or stamps that do not increase strictly);
//   3. any estimated pose is not finite (NaN or ±inf);
//   4. the estimate stops early: the associated stamps span < min_time_coverage of the ground
//      truth's time span;
//   5. it diverged: after origin alignment some position error exceeds
//        max(min_divergence_error_m, divergence_fraction_of_path × L)  (default max(10 m, 0.5·L)),
//      or the estimated speed exceeds max_speed_mps (default 50 m/s, four times the fastest
//      scenario), which catches a blow-up before the position error grows. The speed is the mean
//      over ≥ speed_window_s (0.5 s) so that a filter update's position step at a high output rate
//      (0.2 m in 2.5 ms is 80 m/s) is not mistaken for divergence;
//   6. it lost track: the final position error (origin-aligned) exceeds
//        max(min_final_error_m, max_final_drift_fraction × L)  (default max(2 m, 0.15·L)),
//      i.e. a final drift above 15 cm/m. Check 5's L/2 lets slow IMU-only dead reckoning pass as
//      "ok"; working configurations end far below 15 cm/m (the paper's worst is 1.03 cm/m).
// Docs: docs/metrics.md (docs/results/2026-12-15-failure-lost-check.md).
#pragma once

#include <optional>
#include <string>

#include "rvio/eval/trajectory.h"

namespace rvio::eval {

struct DivergenceBounds {
  double min_divergence_error_m = 10.0;
  double divergence_fraction_of_path = 0.5;
  double max_speed_mps = 50.0;
  double speed_window_s = 0.5;
  double min_time_coverage = 0.9;
  double min_final_error_m = 2.0;
  double max_final_drift_fraction = 0.15;
};

/// "t=12.300 s: x" naming the first non-finite pose, or nullopt.
std::optional<std::string> findNonFinitePose(const Trajectory& trajectory);

/// Checks 4 to 6 on associated trajectories (the estimate origin-aligned); the reason or nullopt.
/// `reference_span_s` is the time span of the whole ground truth, `path_length_m` its length.
std::optional<std::string> divergenceReason(const Trajectory& reference,
                                            const Trajectory& aligned_estimate,
                                            double reference_span_s,
                                            double path_length_m,
                                            const DivergenceBounds& bounds);

}  // namespace rvio::eval
