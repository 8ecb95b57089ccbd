// The harness's messages as ROS 1 messages and back: what BagWriter writes and BagReader reads,
// and what radvio_node and `radvio ros-bridge` publish and subscribe (docs/ros.md).
#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>

#include <stdexcept>
#include <string>

#include "rvio/core/messages.h"
#include "rvio/ros/bag_layout.h"
#include "rvio/sim/stream/dataset.h"

namespace rvio::ros1 {

/// A message that does not fit its mapping (a missing point field, an image encoding): the what()
/// names the field or encoding; the caller adds the topic and message index.
class MessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// ROS 1 time is unsigned: throws MessageError for a negative stamp.
ros::Time rosTime(TimeNs t_ns);
inline TimeNs nanoseconds(const ros::Time& t) { return static_cast<TimeNs>(t.toNSec()); }

/// No orientation (orientation_covariance[0] = -1); covariances from the Kalibr noise densities.
sensor_msgs::Imu imuMessage(const ImuSample& s, const std::string& frame,
                            const sim::ImuCalibration& imu);
sensor_msgs::Image imageMessage(const Image& image, const std::string& frame);
/// Pinhole, plumb_bob without distortion, with `image`'s header.
sensor_msgs::CameraInfo cameraInfoMessage(const PinholeIntrinsics& k,
                                          const sensor_msgs::Image& image);
/// One point per detection, fields x y z doppler [snr] (names from `fields`) as FLOAT64.
sensor_msgs::PointCloud2 cloudMessage(const RadarScan& scan, const RadarFields& fields,
                                      const std::string& frame);

ImuSample imuSample(const sensor_msgs::Imu& m);
/// Throws MessageError for a field not there or not one number, big-endian points, or points that
/// do not fit the data. Points with a non-finite coordinate or speed are dropped.
RadarScan radarScan(const sensor_msgs::PointCloud2& cloud, const RadarFields& fields,
                    TimeNs chirp_duration_ns);
/// Throws MessageError unless mono8, bgr8 or rgb8 of the calibration's size with enough data.
void checkImage(const sensor_msgs::Image& m, const PinholeIntrinsics& k);
/// The image in gray (checked with checkImage first).
cv::Mat grayImage(const sensor_msgs::Image& m);

}  // namespace rvio::ros1
