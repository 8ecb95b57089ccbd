#include <filesystem>

#include "dataset_csv.h"
#include "gray_png_decoder.h"

namespace rvio::sim {

namespace fs = std::filesystem;
using dataset::fail;
using dataset::kCamCsv;
using dataset::kImuCsv;
using dataset::kRadarCsv;
using dataset::kTruthCsv;

namespace {
struct ImageEntry {
  TimeNs t_ns;
  std::string path;
  int line;  // in cam0/data.csv
};
}  // namespace

struct DatasetReader::Data {
  std::string dir;
  DatasetInfo info;
  DatasetCalibration calibration;
  std::vector<GroundTruthState> truth;
  std::vector<ImuSample> imu;
  std::vector<ImageEntry> images;
  std::vector<RadarScan> radar;
};

namespace {

bool exists(const std::string& dir, const std::string& relative) {
  return fs::exists(fs::path(dir) / relative);
}

// Only that it is there: its reader says what else is wrong with it (a directory, a device).
void requireFile(const std::string& dir, const std::string& relative) {
  std::error_code error;
  if (!fs::exists(fs::path(dir) / relative, error)) {
    throw DatasetError(dir + "/" + relative + ": missing (required by the dataset layout)");
  }
}

void readImages(const std::string& dir, const PinholeIntrinsics& k,
                std::vector<ImageEntry>& out) {
  for (const dataset::ImageRow& row : dataset::imagesFromCsv(dataset::readCsv(dir, kCamCsv, 2))) {
    const std::string path = dir + "/cam0/data/" + row.name;
    const std::string where = std::string(kCamCsv) + ":" + std::to_string(row.line);
    int w = 0, h = 0;
    dataset::pngSize(path, where, w, h);
    if (w != k.width || h != k.height) {
      fail(kCamCsv,
           row.line,
           "image " + row.name + " is " + std::to_string(w) + "x" + std::to_string(h) +
               ", cam0/camchain.yaml says " + std::to_string(k.width) + "x" +
               std::to_string(k.height));
    }
    out.push_back({row.t_ns, path, row.line});
  }
}

}  // namespace

DatasetReader::DatasetReader(const std::string& dir) : data_(std::make_unique<Data>()) {
  Data& d = *data_;
  d.dir = dir;
  if (!fs::is_directory(dir)) throw DatasetError(dir + ": no such dataset folder");
  if (exists(dir, "dataset.yaml")) dataset::readInfoYaml(dir + "/dataset.yaml", d.info);
  else d.info.name = fs::path(dir).lexically_normal().filename().string();
  if (d.info.name.empty()) d.info.name = "dataset";

  requireFile(dir, kImuCsv);
  requireFile(dir, "imu0/imu.yaml");
  dataset::readImuYaml(dir + "/imu0/imu.yaml", d.calibration.imu);
  d.imu = dataset::imuFromCsv(dataset::readCsv(dir, kImuCsv, 7));

  if (exists(dir, "cam0")) {
    requireFile(dir, "cam0/camchain.yaml");
    requireFile(dir, kCamCsv);
    PinholeIntrinsics k;
    dataset::readCamchain(dir + "/cam0/camchain.yaml", k, d.calibration.T_BC);
    d.calibration.camera = k;
    readImages(dir, k, d.images);
  }
  if (exists(dir, "radar0")) {
    requireFile(dir, "radar0/radar.yaml");
    requireFile(dir, kRadarCsv);
    sensors::RadarParams params;
    dataset::readRadarYaml(dir + "/radar0/radar.yaml", params, d.calibration.T_BR);
    d.calibration.radar = params;
    d.radar = dataset::radarFromCsv(dataset::readCsv(dir, kRadarCsv, 6),
                                    static_cast<TimeNs>(std::llround(params.chirpDurationNs())));
  }
  if (exists(dir, kTruthCsv)) d.truth = dataset::truthFromCsv(dataset::readCsv(dir, kTruthCsv, 17));
}

DatasetReader::~DatasetReader() = default;

const DatasetInfo& DatasetReader::info() const { return data_->info; }
const DatasetCalibration& DatasetReader::calibration() const { return data_->calibration; }
const std::vector<GroundTruthState>& DatasetReader::groundTruth() const { return data_->truth; }
size_t DatasetReader::imuSamples() const { return data_->imu.size(); }
size_t DatasetReader::images() const { return data_->images.size(); }
size_t DatasetReader::radarScans() const { return data_->radar.size(); }

void DatasetReader::play(MessageSink& sink) const {
  const Data& d = *data_;
  size_t i = 0, c = 0, r = 0;
  dataset::GrayPngDecoder png;
  constexpr TimeNs kEnd = INT64_MAX;
  while (i < d.imu.size() || c < d.images.size() || r < d.radar.size()) {
    const TimeNs ti = i < d.imu.size() ? arrivalNs(d.imu[i]) : kEnd;
    const TimeNs tc = c < d.images.size() ? d.images[c].t_ns : kEnd;
    const TimeNs tr = r < d.radar.size() ? arrivalNs(d.radar[r]) : kEnd;
    // at equal arrival: IMU, image, radar (message_stream.h)
    if (ti <= tc && ti <= tr) {
      sink.onImu(d.imu[i++]);
    } else if (tc <= tr) {
      const ImageEntry& e = d.images[c++];
      Image image;
      image.t_ns = e.t_ns;
      std::string why;
      image.gray = png.read(e.path, why);
      if (image.gray.empty()) fail(kCamCsv, e.line, "image " + e.path + " " + why);
      if (image.gray.type() != CV_8UC1) {
        fail(kCamCsv, e.line, "image " + e.path + " cannot be decoded as 8-bit grayscale PNG");
      }
      const PinholeIntrinsics& k = *d.calibration.camera;
      if (image.gray.cols != k.width || image.gray.rows != k.height) {
        fail(kCamCsv, e.line, "image " + e.path + " has the wrong size");
      }
      sink.onImage(image);
    } else {
      sink.onRadar(d.radar[r++]);
    }
  }
}

}  // namespace rvio::sim
