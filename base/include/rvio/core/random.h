// Counter-based random numbers: the value of draw k of stream s under seed N is a pure function
// of (N, s, k). Adding a sensor, or drawing more from one, never changes another stream.
//
// Streams are named by a string hashed once (e.g. "imu0.accel_noise"); draws are indexed by the
// sample number. The mixer is SplitMix64 (Steele, Lea, Flood 2014), applied to a combination of
// the three keys; normals come from the Box-Muller transform of two uniforms.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace rvio {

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
inline uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// FNV-1a hash of a name, for stream keys.
inline uint64_t hashName(const std::string& name) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

inline RandomStream::RandomStream(uint64_t seed, const std::string& stream_name)
    : key_(mix64(mix64(seed) ^ hashName(stream_name))) {}

inline uint64_t RandomStream::bits(uint64_t index, uint32_t sub) const {
  return mix64(key_ ^ mix64(index * 0x100000001b3ULL + sub));
}

inline double RandomStream::uniform(uint64_t index, uint32_t sub) const {
  // 53 random bits mapped to the open interval (0, 1)
  return (static_cast<double>(bits(index, sub) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

inline double RandomStream::normal(uint64_t index, uint32_t sub) const {
  const double u1 = uniform(index, 2 * sub);
  const double u2 = uniform(index, 2 * sub + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace rvio
