// Association of an estimate with ground truth: the ground-truth pose at exactly every estimate
// stamp (SPEC §5: "ground truth at the estimator's output stamps"). The one implementation used
// by `radvio run` / `replay` (run_folder.h) and `radvio eval`.
//
// For an estimate stamp t (plus estimate_offset_ns) and the ground-truth samples tₖ < t < tₖ₊₁
// that bracket it, s = (t − tₖ) / (tₖ₊₁ − tₖ) ∈ (0, 1):
//   p_IB_I(t) = (1 − s)·p_IB_I,ₖ + s·p_IB_I,ₖ₊₁                  (linear)
//   q_IB(t)   = q_IB,ₖ ⊗ Exp(s·Log(q_IB,ₖ⁻¹ ⊗ q_IB,ₖ₊₁))        (slerp, the shorter arc)
// A stamp equal to a sample's takes that sample unchanged. An estimate stamp is rejected with
// std::invalid_argument (naming the stamp) when it lies outside [t₀, t_N] of the ground truth, or
// when its bracket tₖ₊₁ − tₖ is longer than max_gap_ns: ground truth is never extrapolated and
// never bridged over a gap.
//
// evo (sync.associate_trajectories) instead matches each pose to the nearest stamp within
// --t_max_diff (default 10 ms) without interpolation. Given ground truth at the estimate's
// stamps, as groundtruth_at_stamps/<config>.tum of a run folder, both give the same poses
// (Δt = 0). The default gap of 20 ms keeps every estimate stamp within 10 ms of a ground-truth
// sample, evo's default tolerance; the simulator's ground truth is at 200 Hz (5 ms).
#pragma once

#include "rvio/eval/trajectory.h"

namespace rvio::eval {

struct AssociationOptions {
  TimeNs max_gap_ns = 20'000'000;  ///< longest ground-truth interval interpolated over
  TimeNs estimate_offset_ns = 0;   ///< added to the estimate's stamps (evo --t_offset)
  /// Real recordings: an estimate stamp without ground truth (before it starts, after it ends, in
  /// a gap) is left out and counted instead of rejected; only the overlap is scored.
  bool overlap_only = false;
};

/// Estimate poses an overlap-only association left out, and the time they span.
struct LeftOut {
  int64_t before = 0, after = 0, in_gaps = 0;  ///< poses before t₀, after t_N, in gaps
  double before_s = 0.0, after_s = 0.0;        ///< estimate time before t₀ and after t_N
  int64_t poses() const { return before + after + in_gaps; }
};

/// reference[i] is the ground truth at estimate[i].t_ns; the estimate's stamps include the offset.
struct Association {
  Trajectory reference;
  Trajectory estimate;
  TimeNs largest_gap_ns = 0;  ///< longest ground-truth interval interpolated over (0: all exact)
  LeftOut left_out;           ///< what overlap_only left out (all zero otherwise)
};

/// The ground-truth pose at t_ns (see the header comment). `ground_truth` must have strictly
/// increasing stamps; throws std::invalid_argument otherwise or when t_ns is rejected.
StampedPose groundTruthAt(const Trajectory& ground_truth, TimeNs t_ns, TimeNs max_gap_ns);

/// The ground truth at every estimate stamp (the estimate's stamps need not increase); throws
/// std::invalid_argument as groundTruthAt, unless options.overlap_only (then such stamps are left
/// out and counted in `left_out`).
Association associate(const Trajectory& ground_truth,
                      const Trajectory& estimate,
                      const AssociationOptions& options = {});

}  // namespace rvio::eval
