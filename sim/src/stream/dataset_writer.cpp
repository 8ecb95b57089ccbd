#include <cstdio>
#include <filesystem>
#include <memory>

#include "dataset_csv.h"
#include "gray_png_encoder.h"
#include "rvio/sensors/radar/radar_io.h"

namespace rvio::sim {

namespace fs = std::filesystem;
using dataset::exact;

struct DatasetWriter::Files {
  std::string dir;
  bool camera = false, radar = false, finished = false;
  std::ofstream imu, cam, radar_csv, truth;
  std::unique_ptr<dataset::GrayPngEncoder> png;
  uint64_t png_bytes = 0;
  uint64_t yaml_bytes = 0;

  std::ofstream open(const std::string& relative, const char* header) {
    std::ofstream f(dir + "/" + relative);
    if (!f) throw DatasetError(dir + "/" + relative + ": cannot be written");
    f << header << "\n";
    return f;
  }
  void writeText(const std::string& relative, const std::string& text) {
    std::ofstream f(dir + "/" + relative);
    f << text;
    if (!f) throw DatasetError(dir + "/" + relative + ": cannot be written");
    yaml_bytes += text.size();
  }
};

DatasetWriter::DatasetWriter(const std::string& dir, const DatasetInfo& info,
                             const DatasetCalibration& calibration, int png_compression_level)
    : files_(std::make_unique<Files>()) {
  static_assert(kMaxPngCompressionLevel == dataset::GrayPngEncoder::kMaxLevel);
  if (png_compression_level < 0 || png_compression_level > kMaxPngCompressionLevel) {
    throw DatasetError(dir + ": PNG compression level " + std::to_string(png_compression_level) +
                       " is not allowed (0 = uncompressed, fastest replay, .. " +
                       std::to_string(kMaxPngCompressionLevel) + " = smallest)");
  }
  Files& f = *files_;
  f.dir = dir;
  f.png = std::make_unique<dataset::GrayPngEncoder>(png_compression_level);
  std::error_code ec;
  // never over another dataset: what was there is not ours to remove (radvio record claims an
  // empty folder first, docs/run-folders.md)
  for (const char* old : {"imu0", "cam0", "radar0", "state_groundtruth_estimate0", "dataset.yaml"}) {
    if (fs::exists(fs::symlink_status(fs::path(dir) / old, ec))) {
      throw DatasetError(dir + ": already holds " + old + ": a dataset is written only into an "
                         "empty folder (nothing was changed)");
    }
  }
  fs::create_directories(fs::path(dir) / "imu0", ec);
  if (ec) throw DatasetError(dir + ": cannot create the dataset folder: " + ec.message());
  f.camera = calibration.camera.has_value();
  f.radar = calibration.radar.has_value();
  fs::create_directories(fs::path(dir) / "state_groundtruth_estimate0", ec);
  if (f.camera) fs::create_directories(fs::path(dir) / "cam0" / "data", ec);
  if (f.radar) fs::create_directories(fs::path(dir) / "radar0", ec);
  if (ec) throw DatasetError(dir + ": cannot create the sensor folders: " + ec.message());

  f.writeText("dataset.yaml", dataset::infoYaml(info));
  f.writeText("imu0/imu.yaml", dataset::imuYaml(calibration.imu));
  f.imu = f.open("imu0/data.csv", dataset::kImuHeader);
  f.truth = f.open("state_groundtruth_estimate0/data.csv", dataset::kGroundTruthHeader);
  if (f.camera) {
    f.writeText("cam0/camchain.yaml", dataset::camchainYaml(*calibration.camera, calibration.T_BC));
    f.cam = f.open("cam0/data.csv", dataset::kCamHeader);
  }
  if (f.radar) {
    f.writeText("radar0/radar.yaml", sensors::radarYaml("radar0", *calibration.radar,
                                                        calibration.T_BR));
    f.radar_csv = f.open("radar0/data.csv", dataset::kRadarHeader);
  }
}

DatasetWriter::~DatasetWriter() {
  try {
    finish();
  } catch (...) {
    // the destructor cannot report; finish() does
  }
}

void DatasetWriter::onImu(const ImuSample& m) {
  files_->imu << m.t_ns << ',' << exact(m.gyr_B.x()) << ',' << exact(m.gyr_B.y()) << ','
              << exact(m.gyr_B.z()) << ',' << exact(m.acc_B.x()) << ',' << exact(m.acc_B.y())
              << ',' << exact(m.acc_B.z()) << '\n';
}

void DatasetWriter::onImage(const Image& m) {
  Files& f = *files_;
  if (!f.camera) throw DatasetError(f.dir + ": an image arrived but the dataset has no camera");
  const std::string name = std::to_string(m.t_ns) + ".png";
  const std::string path = f.dir + "/cam0/data/" + name;
  if (m.gray.type() != CV_8UC1 || m.gray.empty()) {
    throw DatasetError(path + ": only 8-bit grayscale images can be recorded");
  }
  const std::vector<uint8_t>& png = f.png->encode(m.gray);
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file || std::fwrite(png.data(), 1, png.size(), file.get()) != png.size() ||
      std::fclose(file.release()) != 0) {
    throw DatasetError(path + ": cannot be written");
  }
  f.png_bytes += png.size();
  f.cam << m.t_ns << ',' << name << '\n';
}

void DatasetWriter::onRadar(const RadarScan& m) {
  Files& f = *files_;
  if (!f.radar) throw DatasetError(f.dir + ": a radar scan arrived but the dataset has no radar");
  if (m.points.empty()) f.radar_csv << m.t_ns << ",,,,,\n";
  for (const RadarPoint& p : m.points) {
    f.radar_csv << m.t_ns << ',' << exact(p.p_R.x()) << ',' << exact(p.p_R.y()) << ','
                << exact(p.p_R.z()) << ',' << exact(p.v_r) << ',' << exact(p.snr_db) << '\n';
  }
}

void DatasetWriter::addGroundTruth(const GroundTruthState& s) {
  std::ofstream& o = files_->truth;
  o << s.t_ns;
  for (double x : {s.p_IB_I.x(), s.p_IB_I.y(), s.p_IB_I.z(), s.q_IB.w(), s.q_IB.x(), s.q_IB.y(),
                   s.q_IB.z(), s.v_I.x(), s.v_I.y(), s.v_I.z(), s.b_g.x(), s.b_g.y(), s.b_g.z(),
                   s.b_a.x(), s.b_a.y(), s.b_a.z()}) {
    o << ',' << exact(x);
  }
  o << '\n';
}

void DatasetWriter::finish() {
  Files& f = *files_;
  if (f.finished) return;
  f.finished = true;
  const std::pair<std::ofstream*, const char*> all[] = {
      {&f.imu, "imu0/data.csv"},
      {&f.cam, "cam0/data.csv"},
      {&f.radar_csv, "radar0/data.csv"},
      {&f.truth, "state_groundtruth_estimate0/data.csv"}};
  for (const auto& [file, name] : all) {
    if (!file->is_open()) continue;
    file->close();
    if (file->fail()) throw DatasetError(f.dir + "/" + name + ": write failed (disk full?)");
  }
}

void writeDatasetInfo(const std::string& dir, const DatasetInfo& info) {
  std::ofstream f(dir + "/dataset.yaml");
  f << dataset::infoYaml(info);
  if (!f) throw DatasetError(dir + "/dataset.yaml: cannot be written");
}

uint64_t DatasetWriter::bytesWritten() const {
  Files& f = *files_;
  uint64_t n = f.png_bytes + f.yaml_bytes;
  for (std::ofstream* file : {&f.imu, &f.cam, &f.radar_csv, &f.truth}) {
    if (file->is_open()) n += static_cast<uint64_t>(std::max<std::streamoff>(0, file->tellp()));
  }
  return n;
}

}  // namespace rvio::sim
