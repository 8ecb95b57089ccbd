// Fast decoding of the dataset's images (private to dataset_*.cpp). Replay spends most of its
// non-estimator time decoding PNGs; libpng's zlib inflate is the bottleneck, and libdeflate
// inflates the same stream several times faster (docs/performance.md, "Replay"). So the common
// case, an 8-bit grayscale non-interlaced PNG (what DatasetWriter writes), is decoded here:
// chunks checked (lengths, CRCs), IDAT inflated by libdeflate (Adler-32 checked), rows
// unfiltered (PNG spec §9). Any other PNG is handed to OpenCV; the pixels are the same either way.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

struct libdeflate_decompressor;

namespace rvio::sim::dataset {

class GrayPngDecoder {
 public:
  GrayPngDecoder();
  ~GrayPngDecoder();
  GrayPngDecoder(const GrayPngDecoder&) = delete;
  GrayPngDecoder& operator=(const GrayPngDecoder&) = delete;

  /// Decodes the PNG file at `path` into a CV_8UC1 image (colour or 16-bit files come back as
  /// OpenCV reads them, for the caller to reject). Returns an empty Mat and sets `why` if the
  /// file cannot be read or decoded.
  cv::Mat read(const std::string& path, std::string& why);
  /// The same for a PNG in memory.
  cv::Mat decode(const uint8_t* png, size_t size, std::string& why);

 private:
  libdeflate_decompressor* inflater_;
  std::vector<uint8_t> file_, idat_, raw_;  // reused between frames
};

}  // namespace rvio::sim::dataset
