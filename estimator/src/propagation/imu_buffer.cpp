#include "rvio/estimator/propagation/imu_buffer.h"

#include <algorithm>

namespace rvio::estimator {

bool ImuBuffer::push(const ImuSample& s) {
  if (!s.acc_B.allFinite() || !s.gyr_B.allFinite()) return false;
  if (!samples_.empty() && s.t_ns <= samples_.back().t_ns) return false;
  samples_.push_back(s);
  return true;
}

bool ImuBuffer::covers(TimeNs t0, TimeNs t1) const {
  return !samples_.empty() && samples_.front().t_ns <= t0 && t1 <= samples_.back().t_ns;
}

ImuSample ImuBuffer::interpolate(TimeNs t) const {
  if (t <= samples_.front().t_ns) return samples_.front();
  if (t >= samples_.back().t_ns) return samples_.back();
  const auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                                   [](const ImuSample& s, TimeNs v) { return s.t_ns < v; });
  const ImuSample& b = *it;
  if (b.t_ns == t) return b;
  const ImuSample& a = *(it - 1);
  const double u = static_cast<double>(t - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  ImuSample out;
  out.t_ns = t;
  out.acc_B = (1.0 - u) * a.acc_B + u * b.acc_B;
  out.gyr_B = (1.0 - u) * a.gyr_B + u * b.gyr_B;
  return out;
}

std::vector<TimeNs> ImuBuffer::stepEnds(TimeNs t0, TimeNs t1) const {
  std::vector<TimeNs> ends;
  for (const ImuSample& s : samples_) {
    if (s.t_ns > t0 && s.t_ns < t1) ends.push_back(s.t_ns);
  }
  ends.push_back(t1);
  return ends;
}

ImuSample ImuBuffer::average(TimeNs t0, TimeNs t1) const {
  ImuSample mean;
  mean.t_ns = t1;
  if (t1 <= t0) return interpolate(t1);
  TimeNs prev = t0;
  ImuSample a = interpolate(t0);
  for (TimeNs t : stepEnds(t0, t1)) {
    const ImuSample b = interpolate(t);
    const double w = static_cast<double>(t - prev);
    mean.acc_B += 0.5 * w * (a.acc_B + b.acc_B);
    mean.gyr_B += 0.5 * w * (a.gyr_B + b.gyr_B);
    a = b;
    prev = t;
  }
  const double total = static_cast<double>(t1 - t0);
  mean.acc_B /= total;
  mean.gyr_B /= total;
  return mean;
}

void ImuBuffer::dropBefore(TimeNs t) {
  while (samples_.size() > 2 && samples_[1].t_ns <= t) samples_.pop_front();
}

}  // namespace rvio::estimator
