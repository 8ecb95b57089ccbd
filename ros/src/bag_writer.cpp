#include "rvio/ros/bag_writer.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cstring>

#include "bag_messages.h"
#include "rvio/sim/stream/dataset_files.h"

namespace rvio::ros1 {

struct BagWriter::State {
  std::string path;
  BagLayout layout;
  sim::DatasetCalibration calibration;
  rosbag::Bag bag;
  bool open = false;
  bool wrote_static = false;
  TimeNs first_ns = 0;
  uint64_t messages = 0;

  template <typename M>
  void write(const std::string& topic, TimeNs bag_ns, const M& msg) {
    if (topic.empty()) return;
    try {
      bag.write(topic, bagTime(bag_ns), msg);
    } catch (const std::exception& e) {
      throw BagError(path + ": topic " + topic + ": cannot be written: " + e.what());
    }
    ++messages;
  }

  std_msgs::Header header(TimeNs t_ns, const std::string& frame) {
    writeStatic(t_ns);
    std_msgs::Header h;
    h.stamp = rosTime(t_ns);
    h.frame_id = frame;
    return h;
  }

  // /tf_static with the extrinsics, at the first message's time
  void writeStatic(TimeNs t_ns) {
    if (wrote_static) return;
    wrote_static = true;
    first_ns = t_ns;
    tf2_msgs::TFMessage tf;
    auto add = [&](const std::string& child, const SensorExtrinsics& T_BS) {
      geometry_msgs::TransformStamped s;
      s.header.stamp = rosTime(t_ns);
      s.header.frame_id = layout.frames.body;
      s.child_frame_id = child;
      s.transform.translation = toVector3(T_BS.p_BS_B);
      s.transform.rotation = toQuaternion(T_BS.q_BS);
      tf.transforms.push_back(s);
    };
    if (calibration.camera) add(layout.frames.camera, calibration.T_BC);
    if (calibration.radar) add(layout.frames.radar, calibration.T_BR);
    if (!tf.transforms.empty()) write(layout.topics.tf_static, t_ns, tf);
  }
};

BagWriter::BagWriter(const std::string& path, const sim::DatasetCalibration& calibration,
                     const BagLayout& layout)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.path = path;
  s.layout = layout;
  s.calibration = calibration;
  try {
    s.bag.open(path, rosbag::bagmode::Write);
  } catch (const std::exception& e) {
    throw BagError(path + ": cannot be written: " + e.what());
  }
  s.open = true;
}

BagWriter::~BagWriter() {
  try {
    finish(sim::DatasetInfo{});
  } catch (...) {
    // the destructor cannot report; finish() does
  }
}

uint64_t BagWriter::messages() const { return state_->messages; }

void BagWriter::onImu(const ImuSample& m) {
  State& s = *state_;
  s.writeStatic(m.t_ns);
  s.write(s.layout.topics.imu, sim::arrivalNs(m),
          imuMessage(m, s.layout.frames.body, s.calibration.imu));
}

void BagWriter::onImage(const Image& m) {
  State& s = *state_;
  s.writeStatic(m.t_ns);
  const sensor_msgs::Image img = imageMessage(m, s.layout.frames.camera);
  s.write(s.layout.topics.image, sim::arrivalNs(m), img);
  if (!s.calibration.camera || s.layout.topics.camera_info.empty()) return;
  s.write(s.layout.topics.camera_info, sim::arrivalNs(m),
          cameraInfoMessage(*s.calibration.camera, img));
}

void BagWriter::onRadar(const RadarScan& m) {
  State& s = *state_;
  s.writeStatic(m.t_ns);
  s.write(s.layout.topics.radar, sim::arrivalNs(m),
          cloudMessage(m, s.layout.radar_fields, s.layout.frames.radar));
}

void BagWriter::addGroundTruth(const sim::GroundTruthState& g) {
  State& s = *state_;
  geometry_msgs::PoseStamped pose;
  pose.header = s.header(g.t_ns, s.layout.frames.world);
  pose.pose.position = toPoint(g.p_IB_I);
  pose.pose.orientation = toQuaternion(g.q_IB);
  s.write(s.layout.topics.pose, g.t_ns, pose);
  nav_msgs::Odometry odom;
  odom.header = pose.header;
  odom.child_frame_id = s.layout.frames.body;
  odom.pose.pose = pose.pose;
  odom.twist.twist.linear = toVector3(g.q_IB.conjugate() * g.v_I);  // in the body frame
  s.write(s.layout.topics.odometry, g.t_ns, odom);
}

void BagWriter::finish(const sim::DatasetInfo& info) {
  State& s = *state_;
  if (!s.open) return;
  const std::string& prefix = s.layout.topics.calibration_prefix;
  if (!prefix.empty()) {
    const sim::DatasetFilesText text = sim::datasetFilesText(info, s.calibration);
    const std::pair<const char*, const std::string*> files[] = {
        {"dataset_yaml", &text.dataset_yaml},
        {"imu_yaml", &text.imu_yaml},
        {"camchain_yaml", &text.camchain_yaml},
        {"radar_yaml", &text.radar_yaml}};
    for (const auto& [topic, content] : files) {
      if (content->empty()) continue;
      std_msgs::String msg;
      msg.data = *content;
      s.write(prefix + "/" + topic, s.first_ns, msg);
    }
  }
  s.open = false;
  try {
    s.bag.close();
  } catch (const std::exception& e) {
    throw BagError(s.path + ": cannot be closed: " + e.what());
  }
}

}  // namespace rvio::ros1
