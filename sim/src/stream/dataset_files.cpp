#include "rvio/sim/stream/dataset_files.h"

#include "dataset_csv.h"
#include "rvio/sensors/radar/radar_io.h"

namespace rvio::sim {

DatasetFilesText datasetFilesText(const DatasetInfo& info, const DatasetCalibration& calibration) {
  DatasetFilesText text;
  text.dataset_yaml = dataset::infoYaml(info);
  text.imu_yaml = dataset::imuYaml(calibration.imu);
  if (calibration.camera) {
    text.camchain_yaml = dataset::camchainYaml(*calibration.camera, calibration.T_BC);
  }
  if (calibration.radar) {
    text.radar_yaml = sensors::radarYaml("radar0", *calibration.radar, calibration.T_BR);
  }
  return text;
}

void readKalibrCamchain(const std::string& path, PinholeIntrinsics& k, SensorExtrinsics& T_BC) {
  dataset::readCamchain(path, k, T_BC);
}

void readKalibrImu(const std::string& path, ImuCalibration& imu) { dataset::readImuYaml(path, imu); }

void readRadarCalibration(const std::string& path, sensors::RadarParams& params,
                          SensorExtrinsics& T_BR) {
  dataset::readRadarYaml(path, params, T_BR);
}

void readDatasetInfo(const std::string& path, DatasetInfo& info) {
  dataset::readInfoYaml(path, info);
}

}  // namespace rvio::sim
