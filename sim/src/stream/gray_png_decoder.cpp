#include "gray_png_decoder.h"

#include <libdeflate.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "png_format.h"
#include "rvio/core/file_read.h"

namespace rvio::sim::dataset {
namespace {


uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<uint8_t>(pa <= pb && pa <= pc ? a : (pb <= pc ? b : c));
}

/// PNG's Sub filter reversed: out[x] = in[x] + out[x - 1] (mod 256), a running byte sum. With
/// SSE2, 16 bytes at a time: a prefix sum within the register in four shifted adds, plus the last
/// byte of the block before (the same sums: addition mod 256 is associative).
void unfilterSub(const uint8_t* in, uint8_t* out, int width) {
  int x = 0;
  uint8_t left = 0;
#if defined(__SSE2__)
  __m128i carry = _mm_setzero_si128();  // the previous block's last byte in every lane
  for (; x + 16 <= width; x += 16) {
    __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + x));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 1));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 2));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 4));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 8));
    v = _mm_add_epi8(v, carry);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + x), v);
    __m128i last = _mm_srli_si128(v, 15);  // byte 15 to lane 0, then to all 16
    last = _mm_unpacklo_epi8(last, last);
    last = _mm_shufflelo_epi16(last, 0);
    carry = _mm_shuffle_epi32(last, 0);
  }
  if (x > 0) left = out[x - 1];
#endif
  for (; x < width; ++x) out[x] = left = static_cast<uint8_t>(in[x] + left);
}

/// Reverses the filter of one row (PNG spec §9.2, one byte per pixel). `up` is null on the first
/// row (the row above counts as zeros). Returns false for an unknown filter type.
bool unfilterRow(uint8_t type, const uint8_t* in, const uint8_t* up, uint8_t* out, int width) {
  switch (type) {
    case 0:
      std::memcpy(out, in, width);
      return true;
    case 1:
      unfilterSub(in, out, width);
      return true;
    case 2:
      if (!up) {
        std::memcpy(out, in, width);
      } else {
        for (int x = 0; x < width; ++x) out[x] = static_cast<uint8_t>(in[x] + up[x]);
      }
      return true;
    case 3:
      for (int x = 0; x < width; ++x) {
        const int left = x ? out[x - 1] : 0, above = up ? up[x] : 0;
        out[x] = static_cast<uint8_t>(in[x] + ((left + above) >> 1));
      }
      return true;
    case 4:
      for (int x = 0; x < width; ++x) {
        const int left = x ? out[x - 1] : 0, above = up ? up[x] : 0;
        const int corner = x && up ? up[x - 1] : 0;
        out[x] = static_cast<uint8_t>(in[x] + paeth(left, above, corner));
      }
      return true;
    default:
      return false;
  }
}

}  // namespace

GrayPngDecoder::GrayPngDecoder() : inflater_(libdeflate_alloc_decompressor()) {
  if (!inflater_) throw std::bad_alloc();
}

GrayPngDecoder::~GrayPngDecoder() { libdeflate_free_decompressor(inflater_); }

cv::Mat GrayPngDecoder::read(const std::string& path, std::string& why) {
  why = fileProblem(path, kImageFile);
  if (!why.empty()) return {};
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    why = "cannot be opened";
    return {};
  }
  // straight into the buffer kept from the last frame (grown when a file does not fit)
  if (file_.size() < (1 << 16)) file_.resize(1 << 16);
  size_t size = 0;
  for (size_t n; (n = std::fread(file_.data() + size, 1, file_.size() - size, f.get())) > 0;) {
    size += n;
    if (size > kImageFile.max_bytes) {
      why = "grew past the limit of an image file while it was read";
      return {};
    }
    if (size == file_.size()) file_.resize(2 * size);
  }
  if (std::ferror(f.get())) {
    why = "cannot be read";
    return {};
  }
  return decode(file_.data(), size, why);
}

cv::Mat GrayPngDecoder::decode(const uint8_t* png, size_t size, std::string& why) {
  if (size < 8 || std::memcmp(png, kPngSignature, 8) != 0) {
    why = "is not a PNG file";
    return {};
  }
  int width = 0, height = 0;
  bool header = false, end = false;
  idat_.clear();
  for (size_t at = 8; !end;) {
    if (size - at < 12) {
      why = "cannot be decoded: truncated (chunk header at byte " + std::to_string(at) + ")";
      return {};
    }
    const uint32_t length = readBe32(png + at);
    const uint8_t* type = png + at + 4;
    const uint8_t* data = png + at + 8;
    if (length > size - at - 12) {
      why = "cannot be decoded: truncated (chunk at byte " + std::to_string(at) + ")";
      return {};
    }
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION  // the fuzz build: mutations reach the rest
    if (libdeflate_crc32(0, type, length + 4) != readBe32(data + length)) {
      why = "cannot be decoded: corrupt chunk (CRC mismatch at byte " + std::to_string(at) + ")";
      return {};
    }
#endif
    if (!header) {
      if (std::memcmp(type, "IHDR", 4) != 0 || length != 13) {
        why = "cannot be decoded: no IHDR chunk first";
        return {};
      }
      width = static_cast<int>(std::min<uint32_t>(readBe32(data), INT32_MAX));
      height = static_cast<int>(std::min<uint32_t>(readBe32(data + 4), INT32_MAX));
      if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide ||
          int64_t{width} * height > kMaxImagePixels) {
        why = "has an unsupported size " + std::to_string(width) + "x" + std::to_string(height) +
              " (at most " + std::to_string(kMaxImageSide) + " per side and " +
              std::to_string(kMaxImagePixels >> 20) + " Mpx)";
        return {};
      }
      // bit depth 8, colour type 0 (gray), compression 0, filter 0, interlace 0; else OpenCV
      if (data[8] != 8 || data[9] != 0 || data[10] != 0 || data[11] != 0 || data[12] != 0) {
        const cv::Mat image = cv::imdecode(cv::Mat(1, static_cast<int>(size), CV_8UC1,
                                                   const_cast<uint8_t*>(png)),
                                           cv::IMREAD_UNCHANGED);
        if (image.empty()) why = "cannot be decoded";
        return image;
      }
      header = true;
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      idat_.insert(idat_.end(), data, data + length);
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      end = true;
    }
    at += 12 + size_t{length};
  }
  const size_t stride = static_cast<size_t>(width) + 1;  // filter type byte + pixels
  // Deflate expands at most 1032:1, so a header asking for more than that of its compressed data
  // is refused before the buffer is sized from it (a small file must not allocate gigabytes).
  if (stride * static_cast<size_t>(height) > 1032 * idat_.size() + 1024) {
    why = "cannot be decoded: image data too short for " + std::to_string(width) + "x" +
          std::to_string(height) + " pixels";
    return {};
  }
  raw_.resize(stride * static_cast<size_t>(height));
  if (libdeflate_zlib_decompress(inflater_, idat_.data(), idat_.size(), raw_.data(), raw_.size(),
                                 nullptr) != LIBDEFLATE_SUCCESS) {
    why = "cannot be decoded: image data corrupt or of the wrong length";
    return {};
  }
  cv::Mat image(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = raw_.data() + stride * y;
    if (!unfilterRow(row[0], row + 1, y ? image.ptr<uint8_t>(y - 1) : nullptr,
                     image.ptr<uint8_t>(y), width)) {
      why = "cannot be decoded: unknown filter type " + std::to_string(row[0]) + " in row " +
            std::to_string(y);
      return {};
    }
  }
  return image;
}

}  // namespace rvio::sim::dataset
