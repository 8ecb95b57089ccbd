// The keys every metrics.json must carry (issue 7 §3, docs/metrics.md "metrics.json"), spelled
// out here for the tests independently of the reader's own checks (rvio/eval/run_metrics.h).
#pragma once

namespace rvio::test_support {

/// Per run: numbers (null only when unknown).
inline constexpr const char* kRunMetricKeys[] = {"length_m", "duration_s", "real_time_factor"};

/// Per configuration, beside "status": numbers (null only when they cannot be computed).
inline constexpr const char* kConfigurationMetricKeys[] = {"ape_m",
                                                           "rpe10_m",
                                                           "rpe10_all_pairs_m",
                                                           "drift_cm_per_m",
                                                           "return_to_start_cm_per_m",
                                                           "ms_per_image",
                                                           "ms_per_radar_scan"};

}  // namespace rvio::test_support
