// Tests for sensors/src/imu/imu_params.cpp: the IMU's defaults and its settings section.
#include "rvio/sensors/imu/imu_params.h"

#include <gtest/gtest.h>

#include "rvio/config/yaml_config.h"

namespace rvio::sensors {
namespace {

TEST(ImuParams, DefaultsAreTheVn100OfTheSpec) {
  const ImuParams p;
  EXPECT_EQ(p.rate_hz, 200.0);
  EXPECT_EQ(p.accelerometer_noise_density, 1.4e-3);
  EXPECT_EQ(p.gyroscope_noise_density, 5.5e-5);
  EXPECT_EQ(p.accelerometer_random_walk, 8.5e-5);
  EXPECT_EQ(p.gyroscope_random_walk, 1.7e-6);
}

TEST(ImuParams, ReadsKeysAndReportsEveryProblem) {
  config::Diagnostics diag("imu.yaml");
  const YAML::Node root = config::parseYamlString(
      "rate_hz: -5\ngyroscope_noise_density: abc\naccelerometer_random_walk: 1e-4\ntypo: 1\n",
      diag);
  config::MapReader r(root, "sensors.imu", diag);
  ImuParams p;
  readImuParams(r, p);
  EXPECT_EQ(p.accelerometer_random_walk, 1e-4);
  ASSERT_EQ(diag.issues().size(), 3u);
  EXPECT_EQ(diag.issues()[0].key, "sensors.imu.rate_hz");
  EXPECT_EQ(diag.issues()[1].key, "sensors.imu.gyroscope_noise_density");
  EXPECT_EQ(diag.issues()[2].key, "sensors.imu.typo");
  EXPECT_EQ(diag.issues()[2].line, 4);
}

}  // namespace
}  // namespace rvio::sensors
