#include "rvio/ros/bag_reader.h"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include "bag_messages.h"
#include "rvio/ros/calibration_text.h"
#include "rvio/ros/messages.h"
#include "rvio/sim/stream/dataset_files.h"

namespace rvio::ros1 {

namespace fs = std::filesystem;

namespace {
// What the reader holds (BagReader::Data), visible to the helpers below.
struct Contents {
  std::string path;
  BagLayout layout;
  sim::DatasetInfo info;
  sim::DatasetCalibration calibration;
  std::vector<sim::GroundTruthState> truth;
  std::vector<ImuSample> imu;
  std::vector<RadarScan> radar;
  std::vector<TimeNs> image_stamps;
  std::map<std::string, std::string> types;  // topic -> datatype
  mutable rosbag::Bag bag;
};

constexpr const char* kImuType = "sensor_msgs/Imu";
constexpr const char* kImageType = "sensor_msgs/Image";
constexpr const char* kCloudType = "sensor_msgs/PointCloud2";
constexpr const char* kPoseType = "geometry_msgs/PoseStamped";
constexpr const char* kOdometryType = "nav_msgs/Odometry";
constexpr const char* kStringType = "std_msgs/String";

[[noreturn]] void fail(const std::string& bag, const std::string& topic, size_t index,
                       const std::string& what) {
  throw BagError(bag + ": topic " + topic + ", message " + std::to_string(index) + ": " + what);
}

std::string topicList(const std::map<std::string, std::string>& types) {
  std::string s;
  for (const auto& [topic, type] : types) s += (s.empty() ? "" : ", ") + topic + " (" + type + ")";
  return s.empty() ? "none" : s;
}

// Whether the mapped `topic` is in the bag with one of `allowed` types; a missing topic is an
// error when `required`.
bool checkTopic(const Contents& d, const std::string& topic, const std::string& role,
                std::initializer_list<const char*> allowed, bool required) {
  if (topic.empty()) return false;
  const auto it = d.types.find(topic);
  if (it == d.types.end()) {
    if (!required) return false;
    throw BagError(d.path + ": no topic " + topic + " (the " + role + " of layout '" +
                   d.layout.preset + "'; set topics: in --bag-config); the bag has: " +
                   topicList(d.types));
  }
  std::string names;
  for (const char* a : allowed) {
    if (it->second == a) return true;
    names += (names.empty() ? "" : " or ") + std::string(a);
  }
  throw BagError(d.path + ": topic " + topic + " is " + it->second + ", the " + role +
                 " must be " + names);
}

// Every message of one topic, in bag order, with its index; rosbag's exceptions (a damaged or
// truncated bag) are reported with the topic and the index reached.
template <typename F>
void forEachMessage(const Contents& d, const std::string& topic, F&& f) {
  size_t index = 0;
  try {
    rosbag::View view(d.bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
      f(m, index);
      ++index;
    }
  } catch (const rosbag::BagException& e) {
    fail(d.path, topic, index, std::string("cannot be read (") + e.what() +
                                   "): a truncated or damaged bag; rosbag reindex may repair it");
  } catch (const ros::Exception& e) {
    fail(d.path, topic, index, std::string("cannot be deserialised (") + e.what() + ")");
  }
}

template <typename M>
boost::shared_ptr<M> instantiate(const Contents& d, const rosbag::MessageInstance& m,
                                 size_t index) {
  boost::shared_ptr<M> msg = m.instantiate<M>();
  if (!msg) fail(d.path, m.getTopic(), index, "is " + m.getDataType() + ", not the mapped type");
  return msg;
}

void checkIncreasing(const Contents& d, const std::string& topic, size_t index, TimeNs t,
                     const std::vector<TimeNs>& previous) {
  if (!previous.empty() && t <= previous.back()) {
    fail(d.path, topic, index, "header stamp " + std::to_string(t) + " ns is not later than " +
                                   "message " + std::to_string(index - 1) + "'s (" +
                                   std::to_string(previous.back()) +
                                   " ns): stamps must increase strictly");
  }
}

// The text of a std_msgs/String calibration topic (exactly one message).
std::string embeddedText(const Contents& d, const std::string& topic) {
  std::string text;
  size_t n = 0;
  forEachMessage(d, topic, [&](const rosbag::MessageInstance& m, size_t i) {
    text = instantiate<std_msgs::String>(d, m, i)->data;
    ++n;
  });
  if (n != 1) fail(d.path, topic, n, "expected exactly one message, found " + std::to_string(n));
  return text;
}

// Reads one calibration part: from the layout's file, else from the bag's calibration topic;
// returns false when neither is there.
template <typename F>
bool readCalibration(const Contents& d, const std::string& file, const std::string& part,
                     F&& read) {
  if (!file.empty()) {
    try {
      read(file);
    } catch (const sim::DatasetError& e) {
      throw BagError(e.what());
    }
    return true;
  }
  const std::string& prefix = d.layout.topics.calibration_prefix;
  if (prefix.empty() || !d.types.count(prefix + "/" + part)) return false;
  checkTopic(d, prefix + "/" + part, "calibration", {kStringType}, true);
  readTextAsFile(embeddedText(d, prefix + "/" + part), d.path + " topic " + prefix + "/" + part,
                 read);
  return true;
}

[[noreturn]] void noCalibration(const Contents& d, const std::string& what,
                                const std::string& key, const std::string& part) {
  const std::string& prefix = d.layout.topics.calibration_prefix;
  throw BagError(d.path + ": no " + what + ": give calibration: " + key + ": in --bag-config" +
                 (prefix.empty() ? std::string() : " (the bag has no " + prefix + "/" + part + ")"));
}

// A conversion's MessageError as a BagError naming the topic and message index.
template <typename F>
auto converted(const Contents& d, const std::string& topic, size_t index, F&& convert) {
  try {
    return convert();
  } catch (const MessageError& e) {
    fail(d.path, topic, index, e.what());
  }
}

}  // namespace

struct BagReader::Data : Contents {};

BagReader::BagReader(const std::string& path, const BagLayout& layout)
    : data_(std::make_unique<Data>()) {
  Data& d = *data_;
  d.path = path;
  d.layout = layout;
  if (!fs::is_regular_file(path)) throw BagError(path + ": no such bag file");
  try {
    d.bag.open(path, rosbag::bagmode::Read);
    rosbag::View all(d.bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) d.types[c->topic] = c->datatype;
  } catch (const rosbag::BagException& e) {
    throw BagError(path + ": cannot be read as a ROS 1 bag (" + e.what() +
                   "): not a bag, or truncated (rosbag reindex may repair it)");
  }
  const BagTopics& t = layout.topics;

  // calibration: the layout's files, else the bag's own topics
  if (!readCalibration(d, layout.calibration.dataset_info, "dataset_yaml",
                       [&](const std::string& f) { sim::readDatasetInfo(f, d.info); })) {
    d.info.name = fs::path(path).stem().string();
  }
  if (!layout.name.empty()) d.info.name = layout.name;
  if (!readCalibration(d, layout.calibration.imu, "imu_yaml",
                       [&](const std::string& f) { sim::readKalibrImu(f, d.calibration.imu); })) {
    noCalibration(d, "IMU noise model", "imu", "imu_yaml");
  }
  checkTopic(d, t.imu, "IMU", {kImuType}, true);
  const bool camera = checkTopic(d, t.image, "camera", {kImageType}, true);
  const bool radar = checkTopic(d, t.radar, "radar", {kCloudType}, true);
  if (camera) {
    PinholeIntrinsics k;
    if (!readCalibration(d, layout.calibration.camchain, "camchain_yaml", [&](const std::string& f) {
          sim::readKalibrCamchain(f, k, d.calibration.T_BC);
        })) {
      noCalibration(d, "camera calibration", "camchain", "camchain_yaml");
    }
    d.calibration.camera = k;
  }
  if (radar) {
    sensors::RadarParams params;
    if (!readCalibration(d, layout.calibration.radar, "radar_yaml", [&](const std::string& f) {
          sim::readRadarCalibration(f, params, d.calibration.T_BR);
        })) {
      noCalibration(d, "radar calibration", "radar", "radar_yaml");
    }
    d.calibration.radar = params;
  }

  // IMU
  std::vector<TimeNs> stamps;
  forEachMessage(d, t.imu, [&](const rosbag::MessageInstance& m, size_t i) {
    const auto msg = instantiate<sensor_msgs::Imu>(d, m, i);
    const ImuSample s = converted(d, t.imu, i, [&] { return imuSample(*msg); });
    checkIncreasing(d, t.imu, i, s.t_ns, stamps);
    stamps.push_back(s.t_ns);
    d.imu.push_back(s);
  });
  if (d.imu.empty()) throw BagError(path + ": topic " + t.imu + " has no messages");

  // images: checked now, decoded when played
  if (camera) {
    forEachMessage(d, t.image, [&](const rosbag::MessageInstance& m, size_t i) {
      const auto msg = instantiate<sensor_msgs::Image>(d, m, i);
      converted(d, t.image, i, [&] { return checkImage(*msg, *d.calibration.camera); });
      const TimeNs stamp = nanoseconds(msg->header.stamp);
      checkIncreasing(d, t.image, i, stamp, d.image_stamps);
      d.image_stamps.push_back(stamp);
    });
  }

  // radar
  if (radar) {
    const auto chirp_ns = static_cast<TimeNs>(std::llround(d.calibration.radar->chirpDurationNs()));
    stamps.clear();
    forEachMessage(d, t.radar, [&](const rosbag::MessageInstance& m, size_t i) {
      const auto msg = instantiate<sensor_msgs::PointCloud2>(d, m, i);
      d.radar.push_back(converted(d, t.radar, i, [&] {
        return radarScan(*msg, layout.radar_fields, chirp_ns);
      }));
      checkIncreasing(d, t.radar, i, d.radar.back().t_ns, stamps);
      stamps.push_back(d.radar.back().t_ns);
    });
  }

  // ground truth: the pose topic, else the odometry topic (optional, as in a dataset)
  std::string truth_topic;
  if (checkTopic(d, t.pose, "ground-truth pose", {kPoseType, kOdometryType}, false)) {
    truth_topic = t.pose;
  } else if (checkTopic(d, t.odometry, "ground-truth odometry", {kOdometryType}, false)) {
    truth_topic = t.odometry;
  }
  if (!truth_topic.empty()) {
    stamps.clear();
    forEachMessage(d, truth_topic, [&](const rosbag::MessageInstance& m, size_t i) {
      sim::GroundTruthState g;
      if (const auto pose = m.instantiate<geometry_msgs::PoseStamped>()) {
        g.t_ns = nanoseconds(pose->header.stamp);
        g.p_IB_I = fromVector3(pose->pose.position);
        g.q_IB = fromQuaternion(pose->pose.orientation);
      } else {
        const auto odom = instantiate<nav_msgs::Odometry>(d, m, i);
        g.t_ns = nanoseconds(odom->header.stamp);
        g.p_IB_I = fromVector3(odom->pose.pose.position);
        g.q_IB = fromQuaternion(odom->pose.pose.orientation);
        g.v_I = g.q_IB * fromVector3(odom->twist.twist.linear);
      }
      checkIncreasing(d, truth_topic, i, g.t_ns, stamps);
      stamps.push_back(g.t_ns);
      d.truth.push_back(g);
    });
  }
}

BagReader::~BagReader() = default;

const sim::DatasetInfo& BagReader::info() const { return data_->info; }
const sim::DatasetCalibration& BagReader::calibration() const { return data_->calibration; }
const std::vector<sim::GroundTruthState>& BagReader::groundTruth() const { return data_->truth; }
size_t BagReader::imuSamples() const { return data_->imu.size(); }
size_t BagReader::images() const { return data_->image_stamps.size(); }
size_t BagReader::radarScans() const { return data_->radar.size(); }

void BagReader::play(sim::MessageSink& sink) const {
  const Data& d = *data_;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator image_it;
  if (!d.image_stamps.empty()) {
    view = std::make_unique<rosbag::View>(d.bag, rosbag::TopicQuery(d.layout.topics.image));
    image_it = view->begin();
  }
  size_t i = 0, c = 0, r = 0;
  constexpr TimeNs kEnd = INT64_MAX;
  try {
    while (i < d.imu.size() || c < d.image_stamps.size() || r < d.radar.size()) {
      const TimeNs ti = i < d.imu.size() ? sim::arrivalNs(d.imu[i]) : kEnd;
      const TimeNs tc = c < d.image_stamps.size() ? d.image_stamps[c] : kEnd;
      const TimeNs tr = r < d.radar.size() ? sim::arrivalNs(d.radar[r]) : kEnd;
      // at equal arrival: IMU, image, radar (message_stream.h)
      if (ti <= tc && ti <= tr) {
        sink.onImu(d.imu[i++]);
      } else if (tc <= tr) {
        const auto msg = image_it->instantiate<sensor_msgs::Image>();
        Image image;
        image.t_ns = d.image_stamps[c++];
        image.gray = grayImage(*msg);
        ++image_it;
        sink.onImage(image);
      } else {
        sink.onRadar(d.radar[r++]);
      }
    }
  } catch (const rosbag::BagException& e) {
    fail(d.path, d.layout.topics.image, c, std::string("cannot be read (") + e.what() + ")");
  }
}

}  // namespace rvio::ros1
