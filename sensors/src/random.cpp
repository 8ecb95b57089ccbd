#include "rvio/sensors/random.h"

#include <cmath>

namespace rvio::sensors {

uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

uint64_t hashName(const std::string& name) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

RandomStream::RandomStream(uint64_t seed, const std::string& stream_name)
    : key_(mix64(mix64(seed) ^ hashName(stream_name))) {}

uint64_t RandomStream::bits(uint64_t index, uint32_t sub) const {
  return mix64(key_ ^ mix64(index * 0x100000001b3ULL + sub));
}

double RandomStream::uniform(uint64_t index, uint32_t sub) const {
  // 53 random bits mapped to the open interval (0, 1)
  return (static_cast<double>(bits(index, sub) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double RandomStream::normal(uint64_t index, uint32_t sub) const {
  const double u1 = uniform(index, 2 * sub);
  const double u2 = uniform(index, 2 * sub + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace rvio::sensors
