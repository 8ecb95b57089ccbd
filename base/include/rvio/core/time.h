// Time: int64_t nanoseconds inside, seconds only at file boundaries (see conventions.h).
#pragma once

#include <cmath>
#include <cstdint>

namespace rvio {

using TimeNs = int64_t;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;

/// Seconds (file boundary) -> nanoseconds, rounded to the nearest nanosecond.
inline TimeNs secondsToNs(double seconds) { return static_cast<TimeNs>(std::llround(seconds * 1e9)); }

/// Nanoseconds -> seconds, for output files and for arithmetic in SI units.
inline double nsToSeconds(TimeNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }

}  // namespace rvio
