// One input of each dataset fuzz target (and of the unit tests FuzzRegressions.*): the CSVs and
// YAMLs of a dataset folder and its PNG decoder. Each returns normally for an accepted or refused
// file (DatasetError, or the decoder's reason) and throws std::logic_error when a promise is
// broken; anything else escapes too, and is a finding.
#pragma once

#include <libdeflate.h>

#include <algorithm>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../sim/src/stream/dataset_csv.h"
#include "../../sim/src/stream/gray_png_decoder.h"
#include "../../sim/src/stream/png_format.h"

namespace rvio::fuzz {

/// The dataset's CSV files, as the targets name them.
enum class CsvFile { kImu, kCamera, kRadar, kGroundTruth };

inline void csvInput(CsvFile file, const std::string& text) {
  using namespace rvio::sim;
  try {
    switch (file) {
      case CsvFile::kImu:
        (void)dataset::imuFromCsv(dataset::parseCsv(text, dataset::kImuCsv, 7));
        break;
      case CsvFile::kCamera:
        (void)dataset::imagesFromCsv(dataset::parseCsv(text, dataset::kCamCsv, 2));
        break;
      case CsvFile::kRadar:
        (void)dataset::radarFromCsv(dataset::parseCsv(text, dataset::kRadarCsv, 6), 50'000);
        break;
      case CsvFile::kGroundTruth:
        (void)dataset::truthFromCsv(dataset::parseCsv(text, dataset::kTruthCsv, 17));
        break;
    }
  } catch (const DatasetError&) {
  }
}

/// The dataset's YAML files.
enum class YamlFile { kCamchain, kImu, kRadar, kDataset };

inline void yamlInput(YamlFile file, const std::string& text) {
  using namespace rvio::sim;
  try {
    if (file == YamlFile::kCamchain) {
      PinholeIntrinsics k;
      SensorExtrinsics T_BC;
      dataset::parseCamchain(text, "cam0/camchain.yaml", k, T_BC);
    } else if (file == YamlFile::kImu) {
      ImuCalibration imu;
      dataset::parseImuYaml(text, "imu0/imu.yaml", imu);
    } else if (file == YamlFile::kRadar) {
      sensors::RadarParams params;
      SensorExtrinsics T_BR;
      dataset::parseRadarYaml(text, "radar0/radar.yaml", params, T_BR);
    } else {
      DatasetInfo info;
      dataset::parseInfoYaml(text, "dataset.yaml", info);
    }
  } catch (const DatasetError&) {
  }
}

namespace detail {

inline void pngChunk(std::vector<uint8_t>& png,
                     const char* type,
                     const uint8_t* data,
                     size_t length) {
  uint8_t header[8];
  sim::dataset::writeBe32(header, static_cast<uint32_t>(length));
  std::memcpy(header + 4, type, 4);
  png.insert(png.end(), header, header + 8);
  if (length > 0) png.insert(png.end(), data, data + length);
  uint32_t crc = libdeflate_crc32(0, type, 4);
  if (length > 0) crc = libdeflate_crc32(crc, data, length);  // a null buffer restarts the CRC
  uint8_t tail[4];
  sim::dataset::writeBe32(tail, crc);
  png.insert(png.end(), tail, tail + 4);
}

/// A valid 8-bit grayscale PNG of `rows` (a filter type byte and `width` pixels per row).
inline std::vector<uint8_t> grayPng(int width, int height, const std::vector<uint8_t>& rows) {
  std::vector<uint8_t> png(sim::dataset::kPngSignature, sim::dataset::kPngSignature + 8);
  uint8_t ihdr[13] = {};
  sim::dataset::writeBe32(ihdr, static_cast<uint32_t>(width));
  sim::dataset::writeBe32(ihdr + 4, static_cast<uint32_t>(height));
  ihdr[8] = 8;  // bit depth; colour type, compression, filter and interlace 0
  pngChunk(png, "IHDR", ihdr, sizeof ihdr);
  libdeflate_compressor* compressor = libdeflate_alloc_compressor(1);
  std::vector<uint8_t> idat(libdeflate_zlib_compress_bound(compressor, rows.size()));
  idat.resize(
      libdeflate_zlib_compress(compressor, rows.data(), rows.size(), idat.data(), idat.size()));
  libdeflate_free_compressor(compressor);
  pngChunk(png, "IDAT", idat.data(), idat.size());
  pngChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace detail

/// The PNG decoder (sim/src/stream/gray_png_decoder.cpp, with its SSE2 row filters), two ways
/// chosen by the first byte:
///  - odd: the rest is a PNG file as it is (the fuzz build skips the CRC checks,
///    FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, so mutations get past them);
///  - even: two bytes give a width (1 to 512), the rest is filtered rows, put into a valid
///    grayscale PNG here, so every filter, width and SSE2 block boundary is reached. The decoder
///    must decode it exactly when every filter type is known, to OpenCV's (libpng's) pixels.
inline void pngInput(const uint8_t* data, size_t size) {
  sim::dataset::GrayPngDecoder decoder;
  if (size < 1) return;
  std::string why;
  if (data[0] & 1) {
    (void)decoder.decode(data + 1, size - 1, why);
    return;
  }
  if (size < 4) return;
  const int width = 1 + ((data[1] | data[2] << 8) % 512);
  const size_t stride = static_cast<size_t>(width) + 1;
  const int height = static_cast<int>(std::max<size_t>(1, (size - 3) / stride));
  std::vector<uint8_t> rows(data + 3, data + size);
  rows.resize(stride * static_cast<size_t>(height), 0);
  const std::vector<uint8_t> png = detail::grayPng(width, height, rows);
  const cv::Mat ours = decoder.decode(png.data(), png.size(), why);
  bool known_filters = true;
  for (int y = 0; y < height; ++y) known_filters = known_filters && rows[stride * y] <= 4;
  if (ours.empty() == known_filters) {
    throw std::logic_error("a PNG with " + std::string(known_filters ? "" : "un") +
                           "known filters was " + (ours.empty() ? "refused: " + why : "decoded"));
  }
  if (ours.empty()) return;
  const cv::Mat theirs = cv::imdecode(
      cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<uint8_t*>(png.data())),
      cv::IMREAD_UNCHANGED);
  if (theirs.size() != ours.size() || theirs.type() != ours.type() ||
      cv::countNonZero(theirs != ours) != 0) {
    throw std::logic_error("decoded pixels differ from OpenCV's");
  }
}

}  // namespace rvio::fuzz
