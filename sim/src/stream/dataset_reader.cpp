#include <filesystem>

#include "dataset_csv.h"
#include "gray_png_decoder.h"

namespace rvio::sim {

namespace fs = std::filesystem;
using dataset::CsvRow;
using dataset::fail;
using dataset::parseDouble;
using dataset::parseStamp;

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

constexpr const char* kImuCsv = "imu0/data.csv";
constexpr const char* kCamCsv = "cam0/data.csv";
constexpr const char* kRadarCsv = "radar0/data.csv";
constexpr const char* kTruthCsv = "state_groundtruth_estimate0/data.csv";

bool exists(const std::string& dir, const std::string& relative) {
  return fs::exists(fs::path(dir) / relative);
}

void requireFile(const std::string& dir, const std::string& relative) {
  if (!fs::is_regular_file(fs::path(dir) / relative)) {
    throw DatasetError(dir + "/" + relative + ": missing (required by the dataset layout)");
  }
}

std::vector<ImuSample> readImu(const std::string& dir) {
  std::vector<ImuSample> out;
  TimeNs previous = -1;
  for (const CsvRow& row : dataset::readCsv(dir, kImuCsv, 7)) {
    ImuSample s;
    s.t_ns = parseStamp(kImuCsv, row, 0);
    if (!out.empty()) dataset::checkIncreasing(kImuCsv, row, s.t_ns, previous);
    previous = s.t_ns;
    static const char* names[] = {"w_x", "w_y", "w_z", "a_x", "a_y", "a_z"};
    for (int i = 0; i < 3; ++i) s.gyr_B[i] = parseDouble(kImuCsv, row, 1 + i, names[i]);
    for (int i = 0; i < 3; ++i) s.acc_B[i] = parseDouble(kImuCsv, row, 4 + i, names[3 + i]);
    out.push_back(s);
  }
  if (out.empty()) fail(kImuCsv, 0, "has no samples");
  return out;
}

std::vector<GroundTruthState> readTruth(const std::string& dir) {
  std::vector<GroundTruthState> out;
  TimeNs previous = -1;
  for (const CsvRow& row : dataset::readCsv(dir, kTruthCsv, 17)) {
    GroundTruthState s;
    s.t_ns = parseStamp(kTruthCsv, row, 0);
    if (!out.empty()) dataset::checkIncreasing(kTruthCsv, row, s.t_ns, previous);
    previous = s.t_ns;
    double v[16];
    for (int i = 0; i < 16; ++i) v[i] = parseDouble(kTruthCsv, row, 1 + i, "state");
    s.p_IB_I = {v[0], v[1], v[2]};
    s.q_IB = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
    if (std::abs(s.q_IB.norm() - 1.0) > 1e-6) fail(kTruthCsv, row.line, "q_RS is not a unit quaternion");
    s.v_I = {v[7], v[8], v[9]};
    s.b_g = {v[10], v[11], v[12]};
    s.b_a = {v[13], v[14], v[15]};
    out.push_back(s);
  }
  return out;
}

void readImages(const std::string& dir, const PinholeIntrinsics& k,
                std::vector<ImageEntry>& out) {
  TimeNs previous = -1;
  for (const CsvRow& row : dataset::readCsv(dir, kCamCsv, 2)) {
    const TimeNs t = parseStamp(kCamCsv, row, 0);
    if (!out.empty()) dataset::checkIncreasing(kCamCsv, row, t, previous);
    previous = t;
    const std::string& name = row.fields[1];
    if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos) {
      fail(kCamCsv, row.line, "filename '" + name + "' must be a file name inside cam0/data/");
    }
    const std::string path = dir + "/cam0/data/" + name;
    const std::string where = std::string(kCamCsv) + ":" + std::to_string(row.line);
    int w = 0, h = 0;
    dataset::pngSize(path, where, w, h);
    if (w != k.width || h != k.height) {
      fail(kCamCsv, row.line, "image " + name + " is " + std::to_string(w) + "x" +
                                  std::to_string(h) + ", cam0/camchain.yaml says " +
                                  std::to_string(k.width) + "x" + std::to_string(k.height));
    }
    out.push_back({t, path, row.line});
  }
}

std::vector<RadarScan> readRadar(const std::string& dir, TimeNs chirp_ns) {
  std::vector<RadarScan> out;
  bool last_was_empty = false;
  for (const CsvRow& row : dataset::readCsv(dir, kRadarCsv, 6)) {
    const TimeNs t = parseStamp(kRadarCsv, row, 0);
    bool empty_marker = true;
    for (int i = 1; i < 6; ++i) empty_marker = empty_marker && row.fields[i].empty();
    const bool new_scan = out.empty() || t != out.back().t_ns;
    if (!new_scan && (empty_marker || last_was_empty)) {
      fail(kRadarCsv, row.line, "a scan without points ('stamp,,,,,') must be its stamp's only row");
    }
    if (new_scan && !out.empty() && t < out.back().t_ns) {
      fail(kRadarCsv, row.line, "timestamp " + std::to_string(t) + " is earlier than the scan "
                                "before (" + std::to_string(out.back().t_ns) +
                                "): rows must be sorted by time");
    }
    if (new_scan) {
      RadarScan scan;
      scan.t_ns = t;
      scan.chirp_duration_ns = chirp_ns;
      out.push_back(scan);
    }
    last_was_empty = empty_marker;
    if (empty_marker) continue;
    RadarPoint p;
    p.p_R = {parseDouble(kRadarCsv, row, 1, "x"), parseDouble(kRadarCsv, row, 2, "y"),
             parseDouble(kRadarCsv, row, 3, "z")};
    p.v_r = parseDouble(kRadarCsv, row, 4, "v_r");
    p.snr_db = parseDouble(kRadarCsv, row, 5, "snr");
    out.back().points.push_back(p);
  }
  return out;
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
  d.imu = readImu(dir);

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
    d.radar = readRadar(dir, static_cast<TimeNs>(std::llround(params.chirpDurationNs())));
  }
  if (exists(dir, kTruthCsv)) d.truth = readTruth(dir);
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
