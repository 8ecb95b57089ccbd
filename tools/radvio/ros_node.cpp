// radvio_node: the built-in estimator as a ROS 1 node (docs/ros.md). Subscribes to the IMU, camera
// and radar topics of a layout (rvio/ros/bag_layout.h, default "radvio"), feeds one configuration
// (default radvio) in arrival order, and publishes each estimate as nav_msgs/Odometry and on /tf.
//
//   radvio_node [--bag-config MAP.yaml] [--config radvio] [--odometry-topic /radvio/odometry]
//
// Calibration: the layout's calibration files, else the latched /radvio/calibration/* topics that
// `radvio ros-bridge` publishes. Messages from the three topics arrive in any order: a message is
// fed once every stream has reached its arrival time (or after 0.5 s without a message), so the
// estimator consumes the stream in the order a replay does. A message older than one already fed
// is dropped and counted.
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <CLI/CLI.hpp>
#include <deque>
#include <fstream>
#include <iostream>
#include <sstream>

#include "rvio/ros/bag_layout.h"
#include "rvio/ros/calibration_text.h"
#include "rvio/ros/messages.h"
#include "rvio/sim/pipeline/configuration_run.h"

namespace rvio::tools {
namespace {

std::string fileText(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The calibration files' text: the layout's files, else the latched calibration topics.
sim::DatasetFilesText calibrationText(ros::NodeHandle& nh, const ros1::BagLayout& layout) {
  sim::DatasetFilesText text;
  if (!layout.calibration.imu.empty()) {
    text.imu_yaml = fileText(layout.calibration.imu);
    text.camchain_yaml = fileText(layout.calibration.camchain);
    text.radar_yaml = fileText(layout.calibration.radar);
    text.dataset_yaml = fileText(layout.calibration.dataset_info);
    return text;
  }
  const std::string& prefix = layout.topics.calibration_prefix;
  std::map<std::string, std::string*> parts = {{"imu_yaml", &text.imu_yaml},
                                               {"camchain_yaml", &text.camchain_yaml},
                                               {"radar_yaml", &text.radar_yaml},
                                               {"dataset_yaml", &text.dataset_yaml}};
  std::set<std::string> received;
  std::vector<ros::Subscriber> subs;
  for (auto& [part, out] : parts) {
    subs.push_back(nh.subscribe<std_msgs::String>(
        prefix + "/" + part, 1, [&, name = part, out = out](const std_msgs::String::ConstPtr& m) {
          *out = m->data;
          received.insert(name);
        }));
  }
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() && received.size() < parts.size() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  if (received.size() < parts.size()) {
    throw std::runtime_error("no calibration on " + prefix + "/{imu,camchain,radar,dataset}_yaml within "
                             "60 s: give calibration files in --bag-config or start radvio ros-bridge");
  }
  return text;
}

class Node {
 public:
  Node(ros::NodeHandle& nh, const ros1::BagLayout& layout, const std::string& config,
       const std::string& odometry_topic)
      : layout_(layout) {
    const sim::DatasetFilesText text = calibrationText(nh, layout);
    calibration_ = ros1::calibrationFromText(text, "calibration");
    sim::DatasetInfo info;
    if (!text.dataset_yaml.empty()) {
      ros1::readTextAsFile(text.dataset_yaml, "calibration/dataset_yaml",
                           [&](const std::string& f) { sim::readDatasetInfo(f, info); });
    }
    run_ = sim::makeConfigurationRun(config, calibration_, info.estimator);
    if (calibration_.radar) {
      chirp_ns_ = static_cast<TimeNs>(std::llround(calibration_.radar->chirpDurationNs()));
    }
    odometry_ = nh.advertise<nav_msgs::Odometry>(odometry_topic, 1000);
    tf_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 1000);
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    imu_sub_ = nh.subscribe(layout.topics.imu, 100000, &Node::onImu, this, hints);
    if (calibration_.camera) {
      image_sub_ = nh.subscribe(layout.topics.image, 10000, &Node::onImage, this, hints);
    }
    if (calibration_.radar) {
      radar_sub_ = nh.subscribe(layout.topics.radar, 10000, &Node::onRadar, this, hints);
    }
    flush_ = nh.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) {
      if ((ros::WallTime::now() - last_message_).toSec() > 0.5) release(true);
    });
    std::printf("radvio_node: %s on %s%s%s -> %s\n", config.c_str(), layout.topics.imu.c_str(),
                calibration_.camera ? (", " + layout.topics.image).c_str() : "",
                calibration_.radar ? (", " + layout.topics.radar).c_str() : "",
                odometry_topic.c_str());
    std::fflush(stdout);
  }

  uint64_t dropped() const { return dropped_; }

 private:
  void onImu(const sensor_msgs::Imu::ConstPtr& m) {
    imu_.push_back(ros1::imuSample(*m));
    arrived();
  }
  void onImage(const sensor_msgs::Image::ConstPtr& m) {
    ros1::checkImage(*m, *calibration_.camera);
    Image image;
    image.t_ns = ros1::nanoseconds(m->header.stamp);
    image.gray = ros1::grayImage(*m);
    images_.push_back(image);
    arrived();
  }
  void onRadar(const sensor_msgs::PointCloud2::ConstPtr& m) {
    radar_.push_back(ros1::radarScan(*m, layout_.radar_fields, chirp_ns_));
    arrived();
  }
  void arrived() {
    last_message_ = ros::WallTime::now();
    release(false);
  }

  // Feeds messages in arrival order (IMU, image, radar at equal times) while every stream has one
  // waiting, or all of them when `all`.
  void release(bool all) {
    constexpr TimeNs kEnd = INT64_MAX;
    for (;;) {
      const bool need_image = calibration_.camera.has_value(), need_radar = calibration_.radar.has_value();
      if (!all && (imu_.empty() || (need_image && images_.empty()) || (need_radar && radar_.empty()))) {
        return;
      }
      const TimeNs ti = imu_.empty() ? kEnd : sim::arrivalNs(imu_.front());
      const TimeNs tc = images_.empty() ? kEnd : sim::arrivalNs(images_.front());
      const TimeNs tr = radar_.empty() ? kEnd : sim::arrivalNs(radar_.front());
      if (ti == kEnd && tc == kEnd && tr == kEnd) return;
      const TimeNs t = std::min({ti, tc, tr});
      if (t < fed_ns_) {
        ++dropped_;
        std::fprintf(stderr, "radvio_node: dropped a message at %lld ns, older than one fed (%lld ns)\n",
                     static_cast<long long>(t), static_cast<long long>(fed_ns_));
      }
      try {
        if (ti == t) {
          if (t >= fed_ns_) run_->onImu(imu_.front());
          imu_.pop_front();
        } else if (tc == t) {
          if (t >= fed_ns_) run_->onImage(images_.front());
          images_.pop_front();
        } else {
          if (t >= fed_ns_) run_->onRadar(radar_.front());
          radar_.pop_front();
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "radvio_node: the estimator failed: %s\n", e.what());
        ros::shutdown();
        return;
      }
      fed_ns_ = std::max(fed_ns_, t);
      publishNew();
    }
  }

  void publishNew() {
    const eval::Trajectory estimate = run_->output().estimate;
    for (; published_ < estimate.size(); ++published_) {
      const eval::StampedPose& p = estimate[published_];
      nav_msgs::Odometry odom;
      odom.header.stamp = ros1::rosTime(p.t_ns);
      odom.header.frame_id = layout_.frames.world;
      odom.child_frame_id = layout_.frames.body;
      odom.pose.pose.position.x = p.p_IB_I.x();
      odom.pose.pose.position.y = p.p_IB_I.y();
      odom.pose.pose.position.z = p.p_IB_I.z();
      odom.pose.pose.orientation.w = p.q_IB.w();
      odom.pose.pose.orientation.x = p.q_IB.x();
      odom.pose.pose.orientation.y = p.q_IB.y();
      odom.pose.pose.orientation.z = p.q_IB.z();
      odometry_.publish(odom);
      tf2_msgs::TFMessage tf;
      geometry_msgs::TransformStamped t;
      t.header = odom.header;
      t.child_frame_id = odom.child_frame_id;
      t.transform.translation.x = p.p_IB_I.x();
      t.transform.translation.y = p.p_IB_I.y();
      t.transform.translation.z = p.p_IB_I.z();
      t.transform.rotation = odom.pose.pose.orientation;
      tf.transforms.push_back(t);
      tf_.publish(tf);
    }
  }

  ros1::BagLayout layout_;
  sim::DatasetCalibration calibration_;
  std::unique_ptr<sim::ConfigurationRun> run_;
  TimeNs chirp_ns_ = 0, fed_ns_ = INT64_MIN;
  std::deque<ImuSample> imu_;
  std::deque<Image> images_;
  std::deque<RadarScan> radar_;
  ros::Publisher odometry_, tf_;
  ros::Subscriber imu_sub_, image_sub_, radar_sub_;
  ros::WallTimer flush_;
  ros::WallTime last_message_ = ros::WallTime::now();
  size_t published_ = 0;
  uint64_t dropped_ = 0;
};

}  // namespace
}  // namespace rvio::tools

int main(int argc, char** argv) {
  ros::init(argc, argv, "radvio_node");  // takes the ROS remapping arguments (name:=...)
  CLI::App app("radvio_node: the built-in estimator as a ROS 1 node (docs/ros.md)");
  std::string bag_config, config = "radvio", odometry_topic = "/radvio/odometry";
  app.add_option("--bag-config", bag_config,
                 "topics, point fields, frames and calibration files (default: the radvio layout)")
      ->type_name("MAP.yaml");
  app.add_option("--config", config, "the estimator configuration: rio, vio, radvio, rrxio")
      ->capture_default_str();
  app.add_option("--odometry-topic", odometry_topic, "where the estimates go")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const rvio::ros1::BagLayout layout =
        bag_config.empty() ? rvio::ros1::BagLayout{} : rvio::ros1::readBagLayout(bag_config);
    ros::NodeHandle nh;
    rvio::tools::Node node(nh, layout, config, odometry_topic);
    ros::spin();
    return node.dropped() > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "radvio_node: " << e.what() << "\n";
    return 1;
  }
}
