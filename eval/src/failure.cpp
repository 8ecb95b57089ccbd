#include "rvio/eval/failure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rvio::eval {
namespace {

std::string format(const char* fmt, double a, double b, double c) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

bool finite(const StampedPose& p) { return p.p_IB_I.allFinite() && p.q_IB.coeffs().allFinite(); }

}  // namespace

std::optional<std::string> findNonFinitePose(const Trajectory& trajectory) {
  for (const StampedPose& p : trajectory) {
    if (!finite(p))
      return format("non-finite pose (NaN or inf) at t=%.3f s", nsToSeconds(p.t_ns), 0, 0);
  }
  return std::nullopt;
}

std::optional<std::string> divergenceReason(const Trajectory& reference,
                                            const Trajectory& aligned_estimate,
                                            double reference_span_s,
                                            double path_length_m,
                                            const DivergenceBounds& bounds) {
  if (aligned_estimate.empty()) return std::string("no estimated pose");
  const double span_s = nsToSeconds(aligned_estimate.back().t_ns - aligned_estimate.front().t_ns);
  if (reference_span_s > 0.0 && span_s < bounds.min_time_coverage * reference_span_s) {
    return format("estimate covers only %.1f s of the %.1f s of ground truth (< %.0f%%)",
                  span_s,
                  reference_span_s,
                  100.0 * bounds.min_time_coverage);
  }
  const double error_bound =
      std::max(bounds.min_divergence_error_m, bounds.divergence_fraction_of_path * path_length_m);
  const TimeNs window_ns = secondsToNs(bounds.speed_window_s);
  size_t lag = 0;
  for (size_t i = 0; i < aligned_estimate.size(); ++i) {
    const double e = (aligned_estimate[i].p_IB_I - reference[i].p_IB_I).norm();
    if (e > error_bound) {
      return format("diverged: position error %.1f m > bound %.1f m at t=%.3f s",
                    e,
                    error_bound,
                    nsToSeconds(aligned_estimate[i].t_ns));
    }
    // mean speed since the latest pose at least speed_window_s earlier
    while (lag + 1 < i && aligned_estimate[i].t_ns - aligned_estimate[lag + 1].t_ns >= window_ns) {
      ++lag;
    }
    const TimeNs dt_ns = aligned_estimate[i].t_ns - aligned_estimate[lag].t_ns;
    if (i == 0 || dt_ns < window_ns) continue;
    const double speed =
        (aligned_estimate[i].p_IB_I - aligned_estimate[lag].p_IB_I).norm() / nsToSeconds(dt_ns);
    if (speed > bounds.max_speed_mps) {
      return format("diverged: speed %.1f m/s > bound %.1f m/s at t=%.3f s",
                    speed,
                    bounds.max_speed_mps,
                    nsToSeconds(aligned_estimate[i].t_ns));
    }
  }
  const double final_error = (aligned_estimate.back().p_IB_I - reference.back().p_IB_I).norm();
  const double final_bound =
      std::max(bounds.min_final_error_m, bounds.max_final_drift_fraction * path_length_m);
  if (final_error > final_bound) {
    return format("lost: final position error %.1f m > bound %.1f m (%.0f cm/m of the path)",
                  final_error,
                  final_bound,
                  100.0 * bounds.max_final_drift_fraction);
  }
  return std::nullopt;
}

}  // namespace rvio::eval
