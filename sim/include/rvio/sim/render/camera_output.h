// What `radvio sim` writes of the camera:
//   cam0/<t_ns>.png   the 8-bit images (EuRoC/ASL layout), cam0.csv
//                     "#timestamp [ns],filename,exposure_ms,gain_db" (the frame's exposure, gain)
//   camchain.yaml     Kalibr camchain: T_cam_imu (p_C = T_cam_imu p_B), pinhole intrinsics
//                     [fx, fy, cx, cy], resolution, no distortion, timeshift 0
//   preview.png       a contact sheet: a grid of frames spread over the run, each with its time
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "rvio/core/messages.h"

namespace rvio::sim {

/// Writes images into DIR/cam0/ and their stamps into DIR/cam0.csv; throws std::runtime_error
/// naming a path that cannot be written.
class ImageFolderWriter {
 public:
  ImageFolderWriter(const std::string& run_dir, const std::string& camera_name = "cam0");
  ~ImageFolderWriter();
  void write(const Image& image);
  uint64_t count() const { return count_; }

 private:
  std::string dir_;
  std::FILE* csv_ = nullptr;
  uint64_t count_ = 0;
};

/// Kalibr's camchain.yaml for one pinhole camera at rate_hz with extrinsics q_BC, p_BC_B.
std::string camchainYaml(const PinholeIntrinsics& k, const SensorExtrinsics& T_BC,
                         const std::string& camera_name = "cam0");

/// Collects every stride-th frame as a thumbnail and lays them out in a grid.
class ContactSheet {
 public:
  /// About `tiles` thumbnails of `tile_width` px out of `expected_frames` frames.
  ContactSheet(uint64_t expected_frames, int tiles = 24, int columns = 6, int tile_width = 240);
  void add(const Image& image);
  /// The grid (CV_8UC1), each tile labelled with its time in seconds; empty if no frame came.
  cv::Mat sheet() const;
  /// Writes sheet() as PNG; throws std::runtime_error if it cannot.
  void writePng(const std::string& path) const;

 private:
  uint64_t stride_;
  int columns_, tile_width_;
  uint64_t seen_ = 0;
  std::vector<Image> tiles_;
};

}  // namespace rvio::sim
