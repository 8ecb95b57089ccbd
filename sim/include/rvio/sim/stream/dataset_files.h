// The text files of a dataset's calibration and info (what DatasetWriter writes beside the CSVs,
// docs/datasets.md), for carriers other than a dataset folder: a ROS bag keeps them as messages
// (rvio/ros/bag_layout.h), a bag's field mapping names Kalibr files of its own.
#pragma once

#include <string>

#include "rvio/sim/stream/dataset.h"

namespace rvio::sim {

/// The files' text; camchain and radar are empty when the calibration has no camera or radar.
struct DatasetFilesText {
  std::string dataset_yaml, imu_yaml, camchain_yaml, radar_yaml;
};

/// The text DatasetWriter writes to dataset.yaml, imu0/imu.yaml, cam0/camchain.yaml and
/// radar0/radar.yaml.
DatasetFilesText datasetFilesText(const DatasetInfo& info, const DatasetCalibration& calibration);

/// Readers of one file each, with the checks of DatasetReader; throw DatasetError naming the file,
/// line and key.
void readKalibrCamchain(const std::string& path, PinholeIntrinsics& k, SensorExtrinsics& T_BC);
void readKalibrImu(const std::string& path, ImuCalibration& imu);
void readRadarCalibration(const std::string& path, sensors::RadarParams& params,
                          SensorExtrinsics& T_BR);
void readDatasetInfo(const std::string& path, DatasetInfo& info);

}  // namespace rvio::sim
