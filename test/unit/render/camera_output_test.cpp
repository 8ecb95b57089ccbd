// Camera outputs of a run: image folder + stamps, Kalibr camchain, contact sheet.
#include "rvio/sim/render/camera_output.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "rvio/sensors/camera/camera_settings.h"

namespace rvio::sim {
namespace {

Image frame(TimeNs t, int value) {
  Image im;
  im.t_ns = t;
  im.gray = cv::Mat(54, 72, CV_8UC1, cv::Scalar(value));
  return im;
}

TEST(CameraOutput, ImageFolderAndStamps) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/camera_output_run";
  std::filesystem::remove_all(dir);
  {
    ImageFolderWriter w(dir);
    w.write(frame(50'000'000, 10));
    Image second = frame(100'000'000, 20);
    second.exposure_ms = 12.5;  // the auto-exposure's settings of that frame
    second.gain_db = 3.25;
    w.write(second);
    EXPECT_EQ(w.count(), 2u);
  }
  const cv::Mat back = cv::imread(dir + "/cam0/100000000.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.type(), CV_8UC1);
  EXPECT_EQ(back.at<uint8_t>(3, 3), 20);
  std::ifstream csv(dir + "/cam0.csv");
  std::string l1, l2, l3;
  std::getline(csv, l1);
  std::getline(csv, l2);
  std::getline(csv, l3);
  EXPECT_EQ(l1, "#timestamp [ns],filename,exposure_ms,gain_db");
  EXPECT_EQ(l2, "50000000,50000000.png,0,0");
  EXPECT_EQ(l3, "100000000,100000000.png,12.5,3.25");
}

TEST(CameraOutput, CamchainHasTheInverseExtrinsicsAndTheIntrinsics) {
  sensors::CameraSettings cs;
  cs.p_BC_B = Eigen::Vector3d(0.1, 0.02, -0.03);
  cs.pitch_down_deg = 20;
  const SensorExtrinsics T_BC = cs.extrinsics();
  const YAML::Node y = YAML::Load(camchainYaml(cs.intrinsics(), T_BC));
  const YAML::Node c = y["cam0"];
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) T(r, k) = c["T_cam_imu"][r][k].as<double>();
  }
  // p_C = T_cam_imu p_B must invert p_B = q_BC p_C + p_BC_B
  const Eigen::Vector3d p_C(0.3, -0.2, 4.0);
  const Eigen::Vector3d p_B = T_BC.q_BS * p_C + T_BC.p_BS_B;
  EXPECT_NEAR((T.topLeftCorner<3, 3>() * p_B + T.topRightCorner<3, 1>() - p_C).norm(), 0, 1e-9);
  EXPECT_EQ(c["intrinsics"][0].as<double>(), 360.0);
  EXPECT_EQ(c["intrinsics"][2].as<double>(), 359.5);
  EXPECT_EQ(c["resolution"][1].as<int>(), 540);
  EXPECT_EQ(c["camera_model"].as<std::string>(), "pinhole");
}

TEST(CameraOutput, ContactSheetGrid) {
  ContactSheet sheet(100, 10, 5, 36);  // every 10th frame, 5 columns, 36 px tiles
  for (int k = 0; k < 100; ++k) sheet.add(frame(k * 50'000'000LL, 2 * k));
  const cv::Mat s = sheet.sheet();
  // 10 tiles of 36x27 in 2 rows of 5, 4 px gaps
  EXPECT_EQ(s.cols, 5 * 40 + 4);
  EXPECT_EQ(s.rows, 2 * 31 + 4);
  // the tile of frame 90 (value 180), away from its label
  EXPECT_EQ(s.at<uint8_t>(4 + 31 + 25, 4 + 4 * 40 + 30), 180);
  EXPECT_THROW(ContactSheet(10).writePng(std::string(RVIO_TEST_TMP_DIR) + "/none.png"),
               std::runtime_error);
}

}  // namespace
}  // namespace rvio::sim
