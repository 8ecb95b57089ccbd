// Where the harness's streams are in a ROS 1 bag: the topics, the radar's point fields, the
// frames, and the calibration files a bag does not carry. A layout is a preset, optionally changed
// by a --bag-config file (docs/ros.md):
//
//   radvio            what `radvio record --format rosbag` writes (the default): its own
//                     calibration and dataset.yaml ride along on /radvio/calibration/* topics
//   radvio-released   the released RadVIO's launch file: /cam0/image_raw, /radar/cloud (points
//                     x y z snr range noise power doppler adjusted_doppler),
//                     /vectornav_driver_node/imu/data
//   irs               the IRS radar-thermal-visual-inertial datasets (RRxIO): /sensor_platform/imu,
//                     /sensor_platform/camera_visual/img, /sensor_platform/radar/scan (points
//                     x y z snr_db v_doppler_mps noise_db range)
//   brio              BRIO (ethz-asl/rio): points x y z doppler snr noise
//
// Radar frame: x forward (the sensor's boresight), as every layout above. The Doppler field is
// the radial speed, negative when the target approaches (rvio/core/messages.h RadarPoint::v_r);
// doppler_sign: -1 flips a driver that reports the opposite.
#pragma once

#include <string>
#include <vector>

namespace rvio::ros1 {

struct BagTopics {
  std::string imu = "/vectornav_driver_node/imu/data";  ///< sensor_msgs/Imu
  std::string image = "/cam0/image_raw";                ///< sensor_msgs/Image
  std::string camera_info = "/cam0/camera_info";        ///< sensor_msgs/CameraInfo
  std::string radar = "/radar/cloud";                   ///< sensor_msgs/PointCloud2
  std::string pose = "/groundtruth/pose";          ///< geometry_msgs/PoseStamped or nav_msgs/Odometry
  std::string odometry = "/groundtruth/odometry";  ///< nav_msgs/Odometry (written; read if no pose)
  std::string tf_static = "/tf_static";            ///< tf2_msgs/TFMessage, the extrinsics
  /// std_msgs/String: the dataset's YAML files (rvio/sim/stream/dataset_files.h), one topic each
  /// (PREFIX/dataset_yaml, imu_yaml, camchain_yaml, radar_yaml); empty: none in the bag.
  std::string calibration_prefix = "/radvio/calibration";
};

/// Per-point fields of the radar's PointCloud2.
struct RadarFields {
  std::string x = "x", y = "y", z = "z";
  std::string doppler = "doppler";  ///< radial speed, m/s
  std::string snr = "snr";          ///< dB; empty: not read (0)
  double doppler_sign = 1.0;        ///< v_r = doppler_sign * field
};

struct BagFrames {
  std::string world = "world", body = "imu", camera = "cam0", radar = "radar";
};

/// Calibration files (paths) for a bag that does not carry its own: a Kalibr camchain (cam0,
/// T_cam_imu), a Kalibr imu.yaml, a radar.yaml (extrinsics q_BR_xyzw, p_BR_B and the radar model,
/// docs/datasets.md). Empty: from the bag's calibration topics.
struct BagCalibrationFiles {
  std::string camchain, imu, radar, dataset_info;
};

struct BagLayout {
  std::string preset = "radvio";
  std::string name;  ///< run folder name; empty: dataset.yaml's, else the bag's file name
  BagTopics topics;
  RadarFields radar_fields;
  BagFrames frames;
  BagCalibrationFiles calibration;
};

/// The names bagLayoutPreset knows, in the order the docs list them.
std::vector<std::string> bagLayoutPresets();

/// A preset; throws std::invalid_argument naming the allowed presets.
BagLayout bagLayoutPreset(const std::string& name);

/// A --bag-config file: `preset:` (default radvio), then any of `name:`, `topics:`,
/// `radar_fields:`, `frames:`, `calibration:` (paths relative to the file). Throws
/// config::ConfigError naming the file, line and key.
BagLayout readBagLayout(const std::string& path);

}  // namespace rvio::ros1
