// Writing the dataset's images (private to dataset_writer.cpp): 8-bit grayscale PNGs (PNG spec
// §11: signature, IHDR, one IDAT, IEND), deflated by libdeflate at a chosen level.
//
// Why not cv::imwrite: a rendered frame with sensor noise shrinks only ~1.6x under deflate, and
// inflating its Huffman-coded literals costs a large share of a replay's CPU (docs/performance.md,
// "Replay"). Level 0 (the recorder's default) writes every row unfiltered
// (filter type 0) into stored deflate blocks: the file is the raw image plus 0.03 % of framing and
// decoding it is a copy. OpenCV cannot write that (with an explicit level libpng picks
// adaptive filters, Paeth included, per row). Levels 1-12 Sub-filter every row first (each byte
// minus its left neighbour, as OpenCV's default does), for folders ~40 % smaller.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

struct libdeflate_compressor;

namespace rvio::sim::dataset {

class GrayPngEncoder {
 public:
  static constexpr int kMaxLevel = 12;  // libdeflate's slowest, smallest

  /// Throws std::invalid_argument for a level outside 0..kMaxLevel.
  explicit GrayPngEncoder(int compression_level);
  ~GrayPngEncoder();
  GrayPngEncoder(const GrayPngEncoder&) = delete;
  GrayPngEncoder& operator=(const GrayPngEncoder&) = delete;

  /// The PNG file of a CV_8UC1 image (throws std::invalid_argument for any other type or an empty
  /// image). The buffer is reused by the next call.
  const std::vector<uint8_t>& encode(const cv::Mat& gray);

 private:
  int level_;
  libdeflate_compressor* deflater_;
  std::vector<uint8_t> raw_, png_;  // reused between frames
};

}  // namespace rvio::sim::dataset
