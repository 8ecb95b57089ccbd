// Tests for ros/src/bag_reader.cpp (and bag_writer.cpp, which writes its input): a bag written from
// a stream reads back as the same stream, and every bad bag is a BagError naming topic, field and
// message index.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>

#include <filesystem>
#include <fstream>

#include "rvio/ros/bag_reader.h"
#include "rvio/ros/bag_writer.h"
#include "support/dataset_fixture.h"

namespace rvio::ros1 {
namespace {

namespace fs = std::filesystem;
const fs::path kTmp = fs::path(RVIO_TEST_TMP_DIR) / "bag_reader";

// Records the messages it is fed, in order.
struct Recorder : sim::MessageSink {
  std::vector<ImuSample> imu;
  std::vector<Image> images;
  std::vector<RadarScan> radar;
  std::string order;
  void onImu(const ImuSample& s) override {
    imu.push_back(s);
    order += 'i';
  }
  void onImage(const Image& m) override {
    images.push_back(m);
    order += 'c';
  }
  void onRadar(const RadarScan& s) override {
    radar.push_back(s);
    order += 'r';
  }
};

// The small dataset of the stream tests (stream/dataset_reader_test), played into a bag.
std::string writeSmallBag(const std::string& name, const BagLayout& layout = {}) {
  fs::create_directories(kTmp);
  const std::string dir = (kTmp / (name + "_dataset")).string();
  fs::remove_all(dir);
  sim::test_support::writeSmallDataset(dir);
  const sim::DatasetReader dataset(dir);
  const std::string bag = (kTmp / (name + ".bag")).string();
  BagWriter writer(bag, dataset.calibration(), layout);
  dataset.play(writer);
  for (const sim::GroundTruthState& g : dataset.groundTruth()) writer.addGroundTruth(g);
  writer.finish(dataset.info());
  return bag;
}

std::string errorOf(const std::string& bag, const BagLayout& layout = {}) {
  try {
    BagReader reader(bag, layout);
    Recorder r;
    reader.play(r);
  } catch (const BagError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BagReader, ReadsBackTheStreamItWasWrittenFrom) {
  const std::string bag = writeSmallBag("roundtrip");
  const sim::DatasetReader dataset((kTmp / "roundtrip_dataset").string());
  Recorder want, got;
  dataset.play(want);
  const BagReader reader(bag);
  reader.play(got);
  EXPECT_EQ(got.order, want.order);
  ASSERT_EQ(got.imu.size(), want.imu.size());
  for (size_t i = 0; i < want.imu.size(); ++i) {
    EXPECT_EQ(got.imu[i].t_ns, want.imu[i].t_ns);
    EXPECT_EQ(got.imu[i].acc_B, want.imu[i].acc_B);  // exact: float64 all the way
    EXPECT_EQ(got.imu[i].gyr_B, want.imu[i].gyr_B);
  }
  ASSERT_EQ(got.images.size(), 3u);
  for (size_t i = 0; i < want.images.size(); ++i) {
    EXPECT_EQ(got.images[i].t_ns, want.images[i].t_ns);
    EXPECT_EQ(cv::norm(got.images[i].gray, want.images[i].gray, cv::NORM_INF), 0.0);
  }
  ASSERT_EQ(got.radar.size(), want.radar.size());
  for (size_t i = 0; i < want.radar.size(); ++i) {
    EXPECT_EQ(got.radar[i].t_ns, want.radar[i].t_ns);
    EXPECT_EQ(got.radar[i].chirp_duration_ns, want.radar[i].chirp_duration_ns);
    ASSERT_EQ(got.radar[i].points.size(), want.radar[i].points.size());
    for (size_t p = 0; p < want.radar[i].points.size(); ++p) {
      EXPECT_EQ(got.radar[i].points[p].p_R, want.radar[i].points[p].p_R);
      EXPECT_EQ(got.radar[i].points[p].v_r, want.radar[i].points[p].v_r);
      EXPECT_EQ(got.radar[i].points[p].snr_db, want.radar[i].points[p].snr_db);
    }
  }
  // calibration and dataset.yaml ride along
  EXPECT_EQ(reader.info().name, "small");
  EXPECT_EQ(reader.info().seed, 7u);
  EXPECT_EQ(reader.info().drift_variant, "return_to_start");
  EXPECT_EQ(reader.info().faults.drop_probability, dataset.info().faults.drop_probability);
  EXPECT_EQ(reader.calibration().imu.gyroscope_noise_density, 1.25e-4);
  ASSERT_TRUE(reader.calibration().camera);
  EXPECT_EQ(reader.calibration().camera->fx, 8.25);
  EXPECT_EQ(reader.calibration().T_BC.p_BS_B, dataset.calibration().T_BC.p_BS_B);
  EXPECT_EQ(reader.calibration().T_BR.q_BS.coeffs(), dataset.calibration().T_BR.q_BS.coeffs());
  ASSERT_EQ(reader.groundTruth().size(), dataset.groundTruth().size());
  EXPECT_EQ(reader.groundTruth().back().p_IB_I, dataset.groundTruth().back().p_IB_I);
  EXPECT_EQ(reader.groundTruth().back().q_IB.coeffs(), dataset.groundTruth().back().q_IB.coeffs());
}

TEST(BagReader, OtherFieldNamesAndTopicsThroughTheLayout) {
  BagLayout irs = bagLayoutPreset("irs");
  irs.topics.calibration_prefix = "/radvio/calibration";  // the small bag's own calibration
  irs.radar_fields.doppler_sign = -1.0;
  const std::string bag = writeSmallBag("irs", irs);
  const BagReader reader(bag, irs);
  Recorder got;
  reader.play(got);
  ASSERT_EQ(got.radar.size(), 5u);
  EXPECT_EQ(got.radar[0].points.at(0).v_r, -std::sqrt(2.0));  // flipped twice
  // read with the radvio layout: its topics are not there
  EXPECT_NE(errorOf(bag).find("no topic /vectornav_driver_node/imu/data"), std::string::npos);
}

TEST(BagReader, MissingTopicIsNamedWithWhatTheBagHas) {
  const std::string bag = writeSmallBag("missing_topic");
  BagLayout layout;
  layout.topics.radar = "/radar/elsewhere";
  const std::string e = errorOf(bag, layout);
  EXPECT_NE(e.find("no topic /radar/elsewhere (the radar of layout 'radvio'"), std::string::npos)
      << e;
  EXPECT_NE(e.find("/radar/cloud (sensor_msgs/PointCloud2)"), std::string::npos) << e;
}

TEST(BagReader, PointCloudWithoutTheNamedFieldNamesFieldAndIndex) {
  const std::string bag = writeSmallBag("missing_field");
  BagLayout layout;
  layout.radar_fields.doppler = "v_doppler_mps";
  const std::string e = errorOf(bag, layout);
  EXPECT_NE(e.find("topic /radar/cloud, message 0: PointCloud2 has no field 'v_doppler_mps'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("its fields: x y z doppler snr"), std::string::npos) << e;
}

TEST(BagReader, OtherImageEncodingIsNamed) {
  const std::string bag = writeSmallBag("encoding");
  {
    rosbag::Bag b(bag, rosbag::bagmode::Append);
    sensor_msgs::Image img;
    img.header.stamp.fromNSec(200'000'000);
    img.encoding = "16UC1";
    img.width = 16;
    img.height = 12;
    img.step = 32;
    img.data.resize(32 * 12);
    ros::Time t;
    b.write("/cam0/image_raw", t.fromNSec(200'000'000), img);
  }
  const std::string e = errorOf(bag);
  EXPECT_NE(e.find("topic /cam0/image_raw, message 3: image encoding '16UC1' (allowed: mono8, "
                   "bgr8, rgb8)"),
            std::string::npos)
      << e;
}

TEST(BagReader, NonMonotonicStampsNameTheMessage) {
  fs::create_directories(kTmp);
  const std::string bag = (kTmp / "stamps.bag").string();
  {
    BagWriter w(bag, sim::test_support::calibration());
    for (TimeNs t : {0, 5'000'000, 10'000'000}) {
      ImuSample s;
      s.t_ns = t;
      w.onImu(s);
    }
    w.finish(sim::DatasetInfo{});
  }
  {
    // received (bag time) after the others, stamped before the last
    rosbag::Bag b(bag, rosbag::bagmode::Append);
    sensor_msgs::Imu late;
    late.header.stamp.fromNSec(7'000'000);
    ros::Time t;
    b.write("/vectornav_driver_node/imu/data", t.fromNSec(20'000'000), late);
  }
  BagLayout layout;
  layout.topics.image.clear();
  layout.topics.radar.clear();
  const std::string e = errorOf(bag, layout);
  EXPECT_NE(e.find("topic /vectornav_driver_node/imu/data, message 3: header stamp 7000000 ns is "
                   "not later than message 2's (10000000 ns)"),
            std::string::npos)
      << e;
}

TEST(BagReader, TruncatedBagIsAnErrorNotACrash) {
  const std::string bag = writeSmallBag("truncated");
  const std::string cut = (kTmp / "truncated_cut.bag").string();
  fs::copy_file(bag, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(bag) / 2);
  const std::string e = errorOf(cut);
  EXPECT_NE(e.find(cut + ": cannot be read as a ROS 1 bag"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(errorOf((kTmp / "no_such.bag").string()).find("no such bag file"), std::string::npos);
}

TEST(BagReader, ForeignBagWithoutCalibrationSaysWhichFileToGive) {
  BagLayout layout = bagLayoutPreset("radvio-released");
  const std::string bag = writeSmallBag("released", layout);
  const std::string e = errorOf(bag, layout);
  EXPECT_NE(e.find("no IMU noise model: give calibration: imu: in --bag-config"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace rvio::ros1
