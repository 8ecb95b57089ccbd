// `radvio record --format rosbag` and `radvio replay BAG.bag` end to end (docs/ros.md): the bag as
// the real ROS tools see it (`rosbag info --yaml`: topics, types, counts), its replay equal to the
// dataset replay of the same flight byte for byte, and bad bags as clear errors with exit 1.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "rvio/process/process.h"
#include "rvio/sim/stream/dataset.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace {

using rvio::test_support::radvio;
using rvio::test_support::readFile;
namespace fs = std::filesystem;

const fs::path kTmp = fs::path(RVIO_TEST_TMP_DIR) / "rosbag_command";
const std::string kShort = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/pipeline_short.yaml";

// The short scenario's flight, recorded once per test program that asks (ctest runs each case in
// its own process, in parallel: each has its own folder). The flight is deterministic: a bag and a
// dataset recorded with the same seed hold the same stream.
class RosbagCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!RVIO_WITH_ROS) GTEST_SKIP() << "radvio built without ROS 1";
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
  static fs::path dir() { return kTmp / std::to_string(::getpid()); }
  static std::string record(const std::string& format, const std::string& out) {
    fs::create_directories(dir());
    const std::string path = (dir() / out).string();
    fs::remove_all(path);
    const auto r = radvio({"record", kShort, "--format", format, "--out", path});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return path;
  }
  static const std::string& bag() {
    static const std::string path = record("rosbag", "run.bag");
    return path;
  }
  static const std::string& dataset() {
    static const std::string path = record("dataset", "dataset");
    return path;
  }
};

TEST_F(RosbagCommand, RosbagInfoListsTheTopicsTypesAndCounts) {
  const auto info = rvio::process::runProcess({"rosbag", "info", "--yaml", bag()});
  ASSERT_EQ(info.exit_code, 0) << info.output;
  const YAML::Node root = YAML::Load(info.output);
  std::map<std::string, std::pair<std::string, size_t>> topics;
  for (const YAML::Node& t : root["topics"]) {
    topics[t["topic"].as<std::string>()] = {t["type"].as<std::string>(),
                                            t["messages"].as<size_t>()};
  }
  const rvio::sim::DatasetReader recorded(dataset());
  using Want = std::pair<std::string, size_t>;
  EXPECT_EQ(topics["/vectornav_driver_node/imu/data"], Want("sensor_msgs/Imu", recorded.imuSamples()));
  EXPECT_EQ(topics["/cam0/image_raw"], Want("sensor_msgs/Image", recorded.images()));
  EXPECT_EQ(topics["/cam0/camera_info"], Want("sensor_msgs/CameraInfo", recorded.images()));
  EXPECT_EQ(topics["/radar/cloud"], Want("sensor_msgs/PointCloud2", recorded.radarScans()));
  EXPECT_EQ(topics["/groundtruth/pose"],
            Want("geometry_msgs/PoseStamped", recorded.groundTruth().size()));
  EXPECT_EQ(topics["/groundtruth/odometry"], Want("nav_msgs/Odometry", recorded.groundTruth().size()));
  EXPECT_EQ(topics["/tf_static"], Want("tf2_msgs/TFMessage", 1u));
  for (const char* part : {"dataset_yaml", "imu_yaml", "camchain_yaml", "radar_yaml"}) {
    EXPECT_EQ(topics[std::string("/radvio/calibration/") + part], Want("std_msgs/String", 1u));
  }
  EXPECT_EQ(topics.size(), 11u);
  EXPECT_GT(recorded.images(), 10u);
  EXPECT_GT(recorded.radarScans(), 10u);
}

TEST_F(RosbagCommand, BagReplayEqualsTheDatasetReplayByteForByte) {
  for (const auto& [input, out] : {std::pair{dataset(), "from_dataset"},
                                   std::pair{bag(), "from_bag"}}) {
    const auto r = radvio({"replay", input, "--no-figures", "--name", "run", "--out",
                           (dir() / out).string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  size_t compared = 0;
  for (const auto& e : fs::directory_iterator(dir() / "from_dataset/run")) {
    if (e.path().extension() != ".tum") continue;
    const std::string a = readFile(e.path().string());
    EXPECT_FALSE(a.empty()) << e.path();
    EXPECT_EQ(a, readFile((dir() / "from_bag/run" / e.path().filename()).string())) << e.path();
    ++compared;
  }
  EXPECT_EQ(compared, 5u);  // groundtruth and the four configurations
}

TEST_F(RosbagCommand, BadBagsAreClearErrors) {
  const fs::path map = dir() / "elsewhere.yaml";
  fs::create_directories(dir());
  std::ofstream(map) << "topics: {radar: /radar/elsewhere}\n";
  auto r = radvio({"replay", bag(), "--bag-config", map.string(), "--out", (dir() / "bad").string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bad bag: " + bag() + ": no topic /radar/elsewhere"), std::string::npos)
      << r.output;
  std::ofstream(map) << "radar_fields: {doppler: v_doppler_mps}\n";
  r = radvio({"replay", bag(), "--bag-config", map.string(), "--out", (dir() / "bad").string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("topic /radar/cloud, message 0: PointCloud2 has no field 'v_doppler_mps'"),
            std::string::npos)
      << r.output;
  std::ofstream(map) << "preset: nope\n";
  r = radvio({"replay", bag(), "--bag-config", map.string(), "--out", (dir() / "bad").string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("elsewhere.yaml:1:9: 'preset' must be one of {radvio, "), std::string::npos)
      << r.output;
  const std::string cut = (dir() / "cut.bag").string();
  fs::copy_file(bag(), cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 3);
  r = radvio({"replay", cut, "--out", (dir() / "bad").string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cut.bag: cannot be read as a ROS 1 bag"), std::string::npos) << r.output;
  r = radvio({"replay", dir().string(), "--bag-config", map.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(RosbagWithoutRos, BagsAreRefusedWithTheReason) {
  if (RVIO_WITH_ROS) GTEST_SKIP() << "radvio built with ROS 1";
  const auto r = radvio({"replay", "run.bag"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("built without ROS 1"), std::string::npos) << r.output;
}

}  // namespace
