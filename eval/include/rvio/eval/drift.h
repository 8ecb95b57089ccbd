// Path length and final-position relative drift (the paper's third metric), in cm/m (= %).
//
//   L = Σ‖qₖ₊₁ − qₖ‖                           path length of the ground truth
//   final drift       = ‖p'_N − q_N‖ / L × 100  p' origin-aligned estimate (see ape.h)
//   return-to-start   = ‖p_N − p₀‖ / L × 100    the estimate alone: the paper's protocol for fog,
//                                               where the flight ends where it started
#pragma once

#include "rvio/eval/trajectory.h"

namespace rvio::eval {

/// Σ‖pₖ₊₁ − pₖ‖ in metres (0 for fewer than two poses).
double pathLength(const Trajectory& trajectory);

/// ‖p'_N − q_N‖ / L × 100 of associated trajectories (last poses); L > 0.
double finalDriftCmPerM(const Trajectory& reference,
                        const Trajectory& aligned_estimate,
                        double path_length_m);

/// ‖p_N − p₀‖ / L × 100 of the estimate; L > 0.
double returnToStartCmPerM(const Trajectory& estimate, double path_length_m);

}  // namespace rvio::eval
