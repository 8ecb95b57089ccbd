// Counter-based random numbers: the value of draw k of stream s under seed N is a pure function
// of (N, s, k). Adding a sensor, or drawing more from one, never changes another stream.
//
// Streams are named by a string hashed once (e.g. "imu0.accel_noise"); draws are indexed by the
// sample number. The mixer is SplitMix64 (Steele, Lea, Flood 2014), applied to a combination of
// the three keys; normals come from the Box-Muller transform of two uniforms.
#pragma once

#include <cstdint>
#include <string>

namespace rvio::sensors {

class RandomStream {
 public:
  RandomStream(uint64_t seed, const std::string& stream_name);

  /// Uniform in (0, 1) (never exactly 0 or 1) of draw `index`, sub-draw `sub`.
  double uniform(uint64_t index, uint32_t sub = 0) const;
  /// Standard normal of draw `index`, sub-draw `sub`.
  double normal(uint64_t index, uint32_t sub = 0) const;

  uint64_t key() const { return key_; }

 private:
  uint64_t bits(uint64_t index, uint32_t sub) const;
  uint64_t key_;
};

/// SplitMix64 finaliser: a bijective 64-bit mixer.
uint64_t mix64(uint64_t x);
/// FNV-1a hash of a name, for stream keys.
uint64_t hashName(const std::string& name);

}  // namespace rvio::sensors
