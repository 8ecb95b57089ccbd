#include "rvio/eval/ape.h"

#include <stdexcept>

namespace rvio::eval {
namespace {
void requireAssociated(const Trajectory& a, const Trajectory& b, const char* who) {
  if (a.size() != b.size() || a.empty()) {
    throw std::invalid_argument(std::string(who) +
                                ": needs associated trajectories of equal, non-zero size");
  }
}
}  // namespace

Trajectory alignOrigin(const Trajectory& reference, const Trajectory& estimate) {
  requireAssociated(reference, estimate, "alignOrigin");
  // T = Q₀·P₀⁻¹: rotation q_Q0·q_P0⁻¹, translation q₀ − R_T·p₀
  const Eigen::Quaterniond q_T = reference[0].q_IB * estimate[0].q_IB.conjugate();
  const Eigen::Vector3d t_T = reference[0].p_IB_I - q_T * estimate[0].p_IB_I;
  Trajectory out = estimate;
  for (StampedPose& p : out) {
    p.p_IB_I = q_T * p.p_IB_I + t_T;
    p.q_IB = (q_T * p.q_IB).normalized();
  }
  return out;
}

std::vector<double> apeTranslationErrors(const Trajectory& reference,
                                         const Trajectory& aligned_estimate) {
  requireAssociated(reference, aligned_estimate, "apeTranslationErrors");
  std::vector<double> e;
  e.reserve(reference.size());
  for (size_t i = 0; i < reference.size(); ++i) {
    e.push_back((aligned_estimate[i].p_IB_I - reference[i].p_IB_I).norm());
  }
  return e;
}

}  // namespace rvio::eval
