#include "gray_png_encoder.h"

#include <libdeflate.h>

#include <cstring>
#include <new>
#include <stdexcept>

#include "png_format.h"

namespace rvio::sim::dataset {
namespace {

constexpr uint8_t kFilterNone = 0, kFilterSub = 1;

/// Appends a chunk's length and type, leaving `length` data bytes to fill at the returned
/// offset; closeChunk then appends the CRC over type and data (PNG spec §5.3).
size_t openChunk(std::vector<uint8_t>& png, const char* type, size_t length) {
  const size_t at = png.size();
  png.resize(at + 8 + length);
  writeBe32(png.data() + at, static_cast<uint32_t>(length));
  std::memcpy(png.data() + at + 4, type, 4);
  return at + 8;
}

void closeChunk(std::vector<uint8_t>& png, size_t data_at) {
  const size_t type_at = data_at - 4, end = png.size();
  png.resize(end + 4);
  writeBe32(png.data() + end, libdeflate_crc32(0, png.data() + type_at, end - type_at));
}

}  // namespace

GrayPngEncoder::GrayPngEncoder(int compression_level) : level_(compression_level) {
  if (level_ < 0 || level_ > kMaxLevel) {
    throw std::invalid_argument("PNG compression level " + std::to_string(level_) +
                                " is outside 0.." + std::to_string(kMaxLevel));
  }
  deflater_ = libdeflate_alloc_compressor(level_);
  if (!deflater_) throw std::bad_alloc();
}

GrayPngEncoder::~GrayPngEncoder() { libdeflate_free_compressor(deflater_); }

const std::vector<uint8_t>& GrayPngEncoder::encode(const cv::Mat& gray) {
  if (gray.type() != CV_8UC1 || gray.empty()) {
    throw std::invalid_argument("a PNG is written from an 8-bit grayscale image only");
  }
  const size_t width = static_cast<size_t>(gray.cols), stride = width + 1;
  raw_.resize(stride * static_cast<size_t>(gray.rows));
  for (int y = 0; y < gray.rows; ++y) {
    const uint8_t* in = gray.ptr<uint8_t>(y);
    uint8_t* out = raw_.data() + stride * y;
    if (level_ == 0) {
      out[0] = kFilterNone;
      std::memcpy(out + 1, in, width);
    } else {
      out[0] = kFilterSub;
      out[1] = in[0];
      for (size_t x = 1; x < width; ++x) out[1 + x] = static_cast<uint8_t>(in[x] - in[x - 1]);
    }
  }
  png_.assign(kPngSignature, kPngSignature + 8);
  const size_t ihdr = openChunk(png_, "IHDR", 13);
  writeBe32(png_.data() + ihdr, static_cast<uint32_t>(gray.cols));
  writeBe32(png_.data() + ihdr + 4, static_cast<uint32_t>(gray.rows));
  // bit depth 8, colour type 0 (gray), deflate, adaptive-filter method 0, no interlace
  const uint8_t rest[5] = {8, 0, 0, 0, 0};
  std::memcpy(png_.data() + ihdr + 8, rest, 5);
  closeChunk(png_, ihdr);

  const size_t bound = libdeflate_zlib_compress_bound(deflater_, raw_.size());
  const size_t idat = openChunk(png_, "IDAT", bound);
  const size_t n =
      libdeflate_zlib_compress(deflater_, raw_.data(), raw_.size(), png_.data() + idat, bound);
  if (n == 0) throw std::runtime_error("PNG: deflate output exceeded its bound");  // cannot happen
  png_.resize(idat + n);
  writeBe32(png_.data() + idat - 8, static_cast<uint32_t>(n));
  closeChunk(png_, idat);
  closeChunk(png_, openChunk(png_, "IEND", 0));
  return png_;
}

}  // namespace rvio::sim::dataset
