#include "rvio/ros/calibration_text.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

namespace rvio::ros1 {

namespace fs = std::filesystem;

void readTextAsFile(const std::string& text, const std::string& where,
                    const std::function<void(const std::string& file)>& read) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() / ("radvio-calibration-" +
                                                    std::to_string(::getpid()) + "-" +
                                                    std::to_string(counter++));
  fs::create_directories(dir);
  const std::string file = (dir / "embedded.yaml").string();
  std::ofstream(file) << text;
  std::string error;
  try {
    read(file);
  } catch (const sim::DatasetError& e) {
    error = e.what();
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (error.empty()) return;
  for (size_t at = error.find(file); at != std::string::npos; at = error.find(file)) {
    error.replace(at, file.size(), where);
  }
  throw BagError(error);
}

sim::DatasetCalibration calibrationFromText(const sim::DatasetFilesText& text,
                                            const std::string& where) {
  sim::DatasetCalibration c;
  readTextAsFile(text.imu_yaml, where + "/imu_yaml",
                 [&](const std::string& f) { sim::readKalibrImu(f, c.imu); });
  if (!text.camchain_yaml.empty()) {
    PinholeIntrinsics k;
    readTextAsFile(text.camchain_yaml, where + "/camchain_yaml",
                   [&](const std::string& f) { sim::readKalibrCamchain(f, k, c.T_BC); });
    c.camera = k;
  }
  if (!text.radar_yaml.empty()) {
    sensors::RadarParams params;
    readTextAsFile(text.radar_yaml, where + "/radar_yaml",
                   [&](const std::string& f) { sim::readRadarCalibration(f, params, c.T_BR); });
    c.radar = params;
  }
  return c;
}

}  // namespace rvio::ros1
