// PNG framing shared by the dataset's reader, decoder and encoder (private to sim/src/stream):
// the file signature and the big-endian 32-bit fields of chunk lengths and IHDR (PNG spec §5).
#pragma once

#include <cstdint>

namespace rvio::sim::dataset {

/// The widest and tallest image a dataset may hold (camchain resolution, PNG header).
inline constexpr int kMaxImageSide = 1 << 15;
/// The most pixels of one image: 64 Mpx (8192 x 8192), 64 MiB decoded.
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 26;

inline constexpr uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

inline uint32_t readBe32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

inline void writeBe32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

}  // namespace rvio::sim::dataset
