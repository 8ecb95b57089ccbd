// Time association of an estimate with a reference (ground truth), as evo's
// sync.associate_trajectories: every pose of the trajectory with fewer poses (the estimate when
// both have as many) is matched to the pose of the other with the nearest stamp, and kept if |Δt| ≤
// max_difference. No interpolation. A pose of the longer trajectory can be matched more than once,
// as in evo.
//
// In simulation, ground truth is written at exactly the estimator's output stamps, so every match
// has Δt = 0 and association adds no error.
#pragma once

#include "rvio/eval/trajectory.h"

namespace rvio::eval {

struct AssociationOptions {
  TimeNs max_difference_ns = 10'000'000;  ///< evo --t_max_diff (default 0.01 s)
  TimeNs estimate_offset_ns = 0;          ///< added to the estimate's stamps (evo --t_offset)
};

/// Matched poses: reference[i] belongs to estimate[i]. Both empty if nothing matched.
struct Association {
  Trajectory reference;
  Trajectory estimate;
  TimeNs max_abs_difference_ns = 0;  ///< largest |Δt| among the accepted matches
};

/// Both trajectories must have increasing stamps (readTum guarantees it); throws
/// std::invalid_argument otherwise.
Association associate(const Trajectory& reference,
                      const Trajectory& estimate,
                      const AssociationOptions& options = {});

}  // namespace rvio::eval
