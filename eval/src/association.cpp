#include "rvio/eval/association.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace rvio::eval {
namespace {

void requireIncreasing(const Trajectory& t, const char* what) {
  for (size_t i = 1; i < t.size(); ++i) {
    if (t[i].t_ns <= t[i - 1].t_ns) {
      throw std::invalid_argument(std::string("associate: ") + what +
                                  " stamps must increase strictly");
    }
  }
}

// Index of the stamp in `stamps` nearest to `t`; the earlier one on a tie (numpy.argmin).
size_t nearest(const std::vector<TimeNs>& stamps, TimeNs t) {
  const auto it = std::lower_bound(stamps.begin(), stamps.end(), t);
  if (it == stamps.begin()) return 0;
  if (it == stamps.end()) return stamps.size() - 1;
  const size_t hi = static_cast<size_t>(it - stamps.begin());
  return (t - stamps[hi - 1] <= stamps[hi] - t) ? hi - 1 : hi;
}

}  // namespace

Association associate(const Trajectory& reference,
                      const Trajectory& estimate,
                      const AssociationOptions& options) {
  requireIncreasing(reference, "reference");
  requireIncreasing(estimate, "estimate");
  Association out;
  if (reference.empty() || estimate.empty()) return out;

  // evo iterates over the shorter trajectory; with equal sizes over the second (the estimate).
  const bool iterate_reference = reference.size() < estimate.size();
  const Trajectory& shorter = iterate_reference ? reference : estimate;
  const Trajectory& longer = iterate_reference ? estimate : reference;
  const TimeNs shorter_offset = iterate_reference ? 0 : options.estimate_offset_ns;
  const TimeNs longer_offset = iterate_reference ? options.estimate_offset_ns : 0;

  std::vector<TimeNs> longer_stamps;
  longer_stamps.reserve(longer.size());
  for (const StampedPose& p : longer) longer_stamps.push_back(p.t_ns + longer_offset);

  for (const StampedPose& s : shorter) {
    const TimeNs t = s.t_ns + shorter_offset;
    const size_t j = nearest(longer_stamps, t);
    const TimeNs dt = std::llabs(longer_stamps[j] - t);
    if (dt > options.max_difference_ns) continue;
    out.max_abs_difference_ns = std::max(out.max_abs_difference_ns, dt);
    out.reference.push_back(iterate_reference ? s : longer[j]);
    out.estimate.push_back(iterate_reference ? longer[j] : s);
  }
  return out;
}

}  // namespace rvio::eval
