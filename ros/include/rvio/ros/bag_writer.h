// Writes the harness's stream as a ROS 1 bag (`radvio record --format rosbag`), in a layout
// (rvio/ros/bag_layout.h, default "radvio"):
//
//   IMU          sensor_msgs/Imu          frame body; no orientation (orientation_covariance[0] =
//                                         -1); covariances from the Kalibr noise densities
//   camera       sensor_msgs/Image mono8  frame camera, stamp mid-exposure
//                sensor_msgs/CameraInfo   the same stamp; plumb_bob, no distortion
//   radar        sensor_msgs/PointCloud2  frame radar (x forward), stamp frame start; one point per
//                                         detection, fields x y z doppler snr as FLOAT64 (the
//                                         doubles of the stream, so a replay is exact)
//   ground truth geometry_msgs/PoseStamped and nav_msgs/Odometry (twist in the body frame)
//   extrinsics   /tf_static: body -> camera, body -> radar
//   calibration  std_msgs/String on PREFIX/{dataset_yaml,imu_yaml,camchain_yaml,radar_yaml}: the
//                dataset's own files (rvio/sim/stream/dataset_files.h), so that `radvio replay`
//                of the bag gives the dataset replay's estimates
//
// Bag time is the message's arrival (message_stream.h: a radar scan at mid-chirp), so `rosbag play`
// publishes in the order the estimator consumed.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "rvio/ros/bag_layout.h"
#include "rvio/sim/stream/dataset.h"
#include "rvio/sim/stream/message_stream.h"

namespace rvio::ros1 {

/// A bag that cannot be read or written, or does not match its layout: the message names the bag,
/// topic, field and message index.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BagWriter : public sim::MessageSink {
 public:
  /// Opens (replaces) `path`; throws BagError if it cannot be written.
  BagWriter(const std::string& path, const sim::DatasetCalibration& calibration,
            const BagLayout& layout = {});
  ~BagWriter() override;

  void onImu(const ImuSample& sample) override;
  void onImage(const Image& image) override;
  void onRadar(const RadarScan& scan) override;
  void addGroundTruth(const sim::GroundTruthState& state);
  /// Writes the calibration topics with `info` (dataset.yaml, known after the flight) and closes
  /// the bag. Also done by the destructor (with an empty info), which cannot report errors.
  void finish(const sim::DatasetInfo& info);
  uint64_t messages() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rvio::ros1
