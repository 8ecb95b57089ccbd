// Tests for ros/src/bag_layout.cpp: the presets and the --bag-config file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rvio/config/yaml_config.h"
#include "rvio/ros/bag_layout.h"

namespace rvio::ros1 {
namespace {

namespace fs = std::filesystem;
const fs::path kTmp = fs::path(RVIO_TEST_TMP_DIR) / "bag_layout";

std::string writeConfig(const std::string& name, const std::string& text) {
  fs::create_directories(kTmp);
  const fs::path p = kTmp / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(BagLayout, PresetsNameTheDriversFields) {
  EXPECT_EQ(bagLayoutPreset("radvio").topics.radar, "/radar/cloud");
  EXPECT_EQ(bagLayoutPreset("radvio").topics.calibration_prefix, "/radvio/calibration");
  const BagLayout irs = bagLayoutPreset("irs");
  EXPECT_EQ(irs.topics.imu, "/sensor_platform/imu");
  EXPECT_EQ(irs.radar_fields.doppler, "v_doppler_mps");
  EXPECT_EQ(irs.radar_fields.snr, "snr_db");
  EXPECT_TRUE(irs.topics.calibration_prefix.empty());
  EXPECT_EQ(bagLayoutPreset("radvio-released").topics.imu, "/vectornav_driver_node/imu/data");
  EXPECT_EQ(bagLayoutPreset("ti-mmwave").radar_fields.doppler, "velocity");
  EXPECT_EQ(bagLayoutPresets().size(), 5u);
  try {
    bagLayoutPreset("ros2");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'ros2' (allowed: radvio, radvio-released, irs"),
              std::string::npos)
        << e.what();
  }
}

TEST(BagLayout, ConfigChangesThePresetAndResolvesFilesBesideIt) {
  const BagLayout l = readBagLayout(writeConfig("irs.yaml",
                                                "preset: irs\n"
                                                "name: flight7\n"
                                                "topics: {radar: /radar/scan2}\n"
                                                "radar_fields: {snr: '', doppler_sign: -1}\n"
                                                "calibration: {camchain: calib/camchain.yaml, "
                                                "imu: /abs/imu.yaml}\n"));
  EXPECT_EQ(l.preset, "irs");
  EXPECT_EQ(l.name, "flight7");
  EXPECT_EQ(l.topics.radar, "/radar/scan2");
  EXPECT_EQ(l.topics.imu, "/sensor_platform/imu");  // kept from the preset
  EXPECT_EQ(l.radar_fields.doppler, "v_doppler_mps");
  EXPECT_TRUE(l.radar_fields.snr.empty());
  EXPECT_EQ(l.radar_fields.doppler_sign, -1.0);
  EXPECT_EQ(l.calibration.camchain, (kTmp / "calib/camchain.yaml").string());
  EXPECT_EQ(l.calibration.imu, "/abs/imu.yaml");
}

TEST(BagLayout, BadConfigNamesFileLineAndKey) {
  const std::string path = writeConfig("bad.yaml",
                                       "topics: {imu: /imu, camera: /cam}\n"
                                       "radar_fields: {doppler_sign: 2}\n");
  try {
    readBagLayout(path);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:1:"), std::string::npos) << what;
    EXPECT_NE(what.find("camera"), std::string::npos) << what;
    EXPECT_NE(what.find("doppler_sign"), std::string::npos) << what;
    EXPECT_NE(what.find("1 or -1"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rvio::ros1
