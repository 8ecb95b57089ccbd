#include "rvio/eval/association.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rvio::eval {
namespace {

void requireIncreasing(const Trajectory& ground_truth) {
  if (ground_truth.empty()) throw std::invalid_argument("associate: the ground truth has no pose");
  for (size_t i = 1; i < ground_truth.size(); ++i) {
    if (ground_truth[i].t_ns <= ground_truth[i - 1].t_ns) {
      throw std::invalid_argument("associate: ground-truth stamps must increase strictly");
    }
  }
}

std::string seconds(TimeNs t_ns) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6f s", nsToSeconds(t_ns));
  return buf;
}

// The pose at t_ns of increasing, non-empty ground truth; `gap_ns` gets the bracket used (0 on an
// exact sample).
StampedPose interpolate(const Trajectory& gt, TimeNs t_ns, TimeNs max_gap_ns, TimeNs& gap_ns) {
  const auto after = std::lower_bound(
      gt.begin(), gt.end(), t_ns, [](const StampedPose& p, TimeNs t) { return p.t_ns < t; });
  if (after != gt.end() && after->t_ns == t_ns) {
    gap_ns = 0;
    return *after;
  }
  if (after == gt.begin() || after == gt.end()) {
    throw std::invalid_argument("associate: estimate stamp t=" + seconds(t_ns) +
                                " is outside the ground truth [" + seconds(gt.front().t_ns) + ", " +
                                seconds(gt.back().t_ns) + "]");
  }
  const StampedPose& a = *(after - 1);
  const StampedPose& b = *after;
  gap_ns = b.t_ns - a.t_ns;
  if (gap_ns > max_gap_ns) {
    throw std::invalid_argument("associate: estimate stamp t=" + seconds(t_ns) +
                                " falls in a ground-truth gap from " + seconds(a.t_ns) + " to " +
                                seconds(b.t_ns) + ", longer than the " + seconds(max_gap_ns) +
                                " allowed");
  }
  const double s = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(gap_ns);
  StampedPose out;
  out.t_ns = t_ns;
  out.p_IB_I = (1.0 - s) * a.p_IB_I + s * b.p_IB_I;
  out.q_IB = a.q_IB.slerp(s, b.q_IB).normalized();  // Eigen's slerp takes the shorter arc
  return out;
}

}  // namespace

StampedPose groundTruthAt(const Trajectory& ground_truth, TimeNs t_ns, TimeNs max_gap_ns) {
  requireIncreasing(ground_truth);
  TimeNs gap_ns = 0;
  return interpolate(ground_truth, t_ns, max_gap_ns, gap_ns);
}

Association associate(const Trajectory& ground_truth,
                      const Trajectory& estimate,
                      const AssociationOptions& options) {
  requireIncreasing(ground_truth);
  Association out;
  out.reference.reserve(estimate.size());
  out.estimate.reserve(estimate.size());
  const TimeNs t0 = ground_truth.front().t_ns, t_end = ground_truth.back().t_ns;
  for (StampedPose p : estimate) {
    p.t_ns += options.estimate_offset_ns;
    TimeNs gap_ns = 0;
    if (options.overlap_only) {
      if (p.t_ns < t0) {
        ++out.left_out.before;
        out.left_out.before_s = std::max(out.left_out.before_s, nsToSeconds(t0 - p.t_ns));
        continue;
      }
      if (p.t_ns > t_end) {
        ++out.left_out.after;
        out.left_out.after_s = std::max(out.left_out.after_s, nsToSeconds(p.t_ns - t_end));
        continue;
      }
      try {
        out.reference.push_back(interpolate(ground_truth, p.t_ns, options.max_gap_ns, gap_ns));
      } catch (const std::invalid_argument&) {  // in a gap of the ground truth
        ++out.left_out.in_gaps;
        continue;
      }
      out.largest_gap_ns = std::max(out.largest_gap_ns, gap_ns);
      out.estimate.push_back(p);
      continue;
    }
    out.reference.push_back(interpolate(ground_truth, p.t_ns, options.max_gap_ns, gap_ns));
    out.largest_gap_ns = std::max(out.largest_gap_ns, gap_ns);
    out.estimate.push_back(p);
  }
  return out;
}

}  // namespace rvio::eval
