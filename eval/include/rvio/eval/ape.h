// Absolute pose error, translation part, after alignment by the initial pose (evo --align_origin).
//
//   T = Q₀·P₀⁻¹            Q: reference poses, P: estimated poses, both after association
//   P'ᵢ = T·Pᵢ             (left-multiplied: a full 6-DoF first-pose alignment, not Umeyama)
//   eᵢ = ‖p'ᵢ − qᵢ‖
#pragma once

#include <vector>

#include "rvio/eval/trajectory.h"

namespace rvio::eval {

/// The estimate left-multiplied by T = Q₀·P₀⁻¹. Trajectories are associated (same size, ≥ 1 pose);
/// throws std::invalid_argument otherwise.
Trajectory alignOrigin(const Trajectory& reference, const Trajectory& estimate);

/// eᵢ = ‖p'ᵢ − qᵢ‖ for an associated, already aligned estimate.
std::vector<double> apeTranslationErrors(const Trajectory& reference,
                                         const Trajectory& aligned_estimate);

}  // namespace rvio::eval
