#include "rvio/eval/drift.h"

#include <stdexcept>

namespace rvio::eval {
namespace {
void requirePositiveLength(double path_length_m) {
  if (!(path_length_m > 0.0)) throw std::invalid_argument("drift: path length must be > 0");
}
}  // namespace

double pathLength(const Trajectory& trajectory) {
  double length = 0.0;
  for (size_t k = 1; k < trajectory.size(); ++k) {
    length += (trajectory[k].p_IB_I - trajectory[k - 1].p_IB_I).norm();
  }
  return length;
}

double finalDriftCmPerM(const Trajectory& reference,
                        const Trajectory& aligned_estimate,
                        double path_length_m) {
  requirePositiveLength(path_length_m);
  if (reference.empty() || reference.size() != aligned_estimate.size()) {
    throw std::invalid_argument("finalDriftCmPerM: needs associated, non-empty trajectories");
  }
  return (aligned_estimate.back().p_IB_I - reference.back().p_IB_I).norm() / path_length_m * 100.0;
}

double returnToStartCmPerM(const Trajectory& estimate, double path_length_m) {
  requirePositiveLength(path_length_m);
  if (estimate.empty()) throw std::invalid_argument("returnToStartCmPerM: empty estimate");
  return (estimate.back().p_IB_I - estimate.front().p_IB_I).norm() / path_length_m * 100.0;
}

}  // namespace rvio::eval
