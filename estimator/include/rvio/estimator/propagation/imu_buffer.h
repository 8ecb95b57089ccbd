// A time-ordered buffer of IMU samples with linear interpolation between samples.
#pragma once

#include <deque>
#include <optional>

#include "rvio/core/messages.h"

namespace rvio::estimator {

class ImuBuffer {
 public:
  /// Appends a sample; returns false (and keeps the buffer) unless it is finite and strictly
  /// newer than the last one.
  bool push(const ImuSample& s);
  bool empty() const { return samples_.empty(); }
  TimeNs newest() const { return samples_.back().t_ns; }
  TimeNs oldest() const { return samples_.front().t_ns; }
  /// True when [t0, t1] lies within the buffered samples.
  bool covers(TimeNs t0, TimeNs t1) const;
  /// The linearly interpolated reading at t (clamped to the buffered span).
  ImuSample interpolate(TimeNs t) const;
  /// Time-weighted mean reading over [t0, t1] (trapezoid rule on the piecewise-linear signal).
  ImuSample average(TimeNs t0, TimeNs t1) const;
  /// Breakpoints in (t0, t1): the sample times strictly inside, followed by t1.
  std::vector<TimeNs> stepEnds(TimeNs t0, TimeNs t1) const;
  /// Forgets samples older than the last one at or before t (keeps what interpolation needs).
  void dropBefore(TimeNs t);
  std::size_t size() const { return samples_.size(); }

 private:
  std::deque<ImuSample> samples_;
};

}  // namespace rvio::estimator
