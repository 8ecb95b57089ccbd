// bench_eval: time to score one long trajectory (association, APE, both RPEs, drift, failure
// checks), the cost `radvio run` adds per configuration, in thread CPU time. Prints figures.
#include <cmath>
#include <cstdio>
#include <ctime>

#include "rvio/eval/drift.h"
#include "rvio/eval/run_metrics.h"

int main() {
  using namespace rvio;
  // thread CPU time: the machine is shared, wall time would count other processes
  const auto cpu_ms = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  };
  // the longest scenario: ~1260 m field flight, ~115 s; estimate and ground truth at 400 Hz
  for (const int rate_hz : {20, 400}) {
    eval::Trajectory gt, est;
    const int n = 115 * rate_hz;
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / rate_hz;
      eval::StampedPose p;
      p.t_ns = secondsToNs(t);
      p.p_IB_I = Eigen::Vector3d(200 * std::sin(0.05 * t), 100 * std::sin(0.1 * t), 5.0);
      p.q_IB = Eigen::AngleAxisd(0.05 * t, Eigen::Vector3d::UnitZ());
      gt.push_back(p);
      p.p_IB_I += Eigen::Vector3d(0.002 * t, -0.001 * t, 0.0005 * t);
      est.push_back(p);
    }
    const double start = cpu_ms();
    const eval::ConfigurationMetrics m = eval::evaluateConfiguration("radvio", gt, est);
    const double ms = cpu_ms() - start;
    std::printf(
        "bench_eval: %6d poses (%3d Hz, 115 s, %.0f m): %.1f ms  (APE %.3f m, RPE %.3f m, "
        "%zu + %zu RPE pairs)\n",
        n,
        rate_hz,
        eval::pathLength(gt),
        ms,
        *m.ape_m,
        *m.rpe10_m,
        m.rpe10->count,
        m.rpe10_all_pairs->count);
  }
  return 0;
}
