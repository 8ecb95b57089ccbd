#include "rvio/sim/render/camera_output.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace rvio::sim {

ImageFolderWriter::ImageFolderWriter(const std::string& run_dir, const std::string& camera_name)
    : dir_((std::filesystem::path(run_dir) / camera_name).string()) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create " + dir_ + ": " + ec.message());
  const std::string csv = (std::filesystem::path(run_dir) / (camera_name + ".csv")).string();
  csv_ = std::fopen(csv.c_str(), "w");
  if (!csv_) throw std::runtime_error("cannot write " + csv);
  std::fputs("#timestamp [ns],filename,exposure_ms,gain_db\n", csv_);
}

ImageFolderWriter::~ImageFolderWriter() {
  if (csv_) std::fclose(csv_);
}

void ImageFolderWriter::write(const Image& image) {
  const std::string name = std::to_string(image.t_ns) + ".png";
  const std::string path = (std::filesystem::path(dir_) / name).string();
  // PNG compression level 1: the images are written at the camera rate
  if (!cv::imwrite(path, image.gray, {cv::IMWRITE_PNG_COMPRESSION, 1})) {
    throw std::runtime_error("cannot write " + path);
  }
  std::fprintf(csv_, "%lld,%s,%.6g,%.6g\n", static_cast<long long>(image.t_ns), name.c_str(),
               image.exposure_ms, image.gain_db);
  if (std::ferror(csv_)) throw std::runtime_error("cannot write the stamps in " + dir_ + ".csv");
  ++count_;
}

std::string camchainYaml(const PinholeIntrinsics& k, const SensorExtrinsics& T_BC,
                         const std::string& camera_name) {
  // Kalibr's T_cam_imu maps IMU (body) points into the camera: the inverse of T_BC
  const Eigen::Matrix3d R_CB = T_BC.q_BS.toRotationMatrix().transpose();
  const Eigen::Vector3d p_CB_C = -R_CB * T_BC.p_BS_B;
  std::ostringstream y;
  y << std::setprecision(12);
  y << camera_name << ":\n  T_cam_imu:\n";
  for (int r = 0; r < 3; ++r) {
    y << "  - [" << R_CB(r, 0) << ", " << R_CB(r, 1) << ", " << R_CB(r, 2) << ", " << p_CB_C(r)
      << "]\n";
  }
  y << "  - [0.0, 0.0, 0.0, 1.0]\n"
    << "  cam_overlaps: []\n"
    << "  camera_model: pinhole\n"
    << "  distortion_coeffs: [0.0, 0.0, 0.0, 0.0]\n"
    << "  distortion_model: radtan\n"
    << "  intrinsics: [" << k.fx << ", " << k.fy << ", " << k.cx << ", " << k.cy << "]\n"
    << "  resolution: [" << k.width << ", " << k.height << "]\n"
    << "  rostopic: /" << camera_name << "/image_raw\n"
    << "  timeshift_cam_imu: 0.0\n";
  return y.str();
}

ContactSheet::ContactSheet(uint64_t expected_frames, int tiles, int columns, int tile_width)
    : stride_(std::max<uint64_t>(1, (expected_frames + tiles - 1) / std::max(tiles, 1))),
      columns_(std::max(columns, 1)),
      tile_width_(std::max(tile_width, 16)) {}

void ContactSheet::add(const Image& image) {
  if (seen_++ % stride_ != 0) return;
  Image tile;
  tile.t_ns = image.t_ns;
  const int h = std::max(1, image.gray.rows * tile_width_ / std::max(image.gray.cols, 1));
  cv::resize(image.gray, tile.gray, cv::Size(tile_width_, h), 0, 0, cv::INTER_AREA);
  tiles_.push_back(tile);
}

cv::Mat ContactSheet::sheet() const {
  if (tiles_.empty()) return {};
  const int gap = 4, th = tiles_.front().gray.rows;
  const int cols = std::min<int>(columns_, static_cast<int>(tiles_.size()));
  const int rows = static_cast<int>((tiles_.size() + cols - 1) / cols);
  cv::Mat out(rows * (th + gap) + gap, cols * (tile_width_ + gap) + gap, CV_8UC1, cv::Scalar(255));
  for (size_t i = 0; i < tiles_.size(); ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    const cv::Rect at(gap + c * (tile_width_ + gap), gap + r * (th + gap), tile_width_, th);
    tiles_[i].gray.copyTo(out(at));
    std::ostringstream label;
    label << std::fixed << std::setprecision(2) << nsToSeconds(tiles_[i].t_ns) << " s";
    // dark outline under white text: readable on any image
    const cv::Point org(at.x + 4, at.y + 16);
    cv::putText(out, label.str(), org, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0), 3);
    cv::putText(out, label.str(), org, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255), 1);
  }
  return out;
}

void ContactSheet::writePng(const std::string& path) const {
  const cv::Mat s = sheet();
  if (s.empty()) throw std::runtime_error("contact sheet " + path + ": no frames");
  if (!cv::imwrite(path, s)) throw std::runtime_error("cannot write " + path);
}

}  // namespace rvio::sim
