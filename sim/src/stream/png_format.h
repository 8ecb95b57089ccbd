// PNG framing shared by the dataset's reader, decoder and encoder (private to sim/src/stream):
// the file signature and the big-endian 32-bit fields of chunk lengths and IHDR (PNG spec §5).
#pragma once

#include <cstdint>

namespace rvio::sim::dataset {

inline constexpr uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

inline uint32_t readBe32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

inline void writeBe32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

}  // namespace rvio::sim::dataset
