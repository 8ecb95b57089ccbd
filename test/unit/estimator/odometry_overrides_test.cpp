// --estimator-config files (odometry_overrides.h): the keys for all configurations, then each
// configuration's own map, over its preset; every bad key named with file, line and dotted key.
#include "rvio/estimator/odometry_overrides.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rvio/estimator/odometry.h"

namespace rvio::estimator::radar {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/odometry_overrides";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

OdometryConfig applied(const OdometryOverrides& o, const std::string& name) {
  OdometryConfig c = OdometryConfig::preset(name);
  applyOdometryOverrides(o, c);
  return c;
}

std::string errorOf(const std::string& name, const std::string& text) {
  try {
    loadOdometryOverrides(writeFile(name, text));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(OdometryOverrides, SharedKeysThenTheConfigurationsOwnMap) {
  const OdometryOverrides o =
      loadOdometryOverrides(writeFile("good.yaml",
                                      "max_features: 30\n"
                                      "radar: {doppler: {noise_variance: 0.01}}\n"
                                      "radvio:\n"
                                      "  max_features: 12\n"
                                      "  vision: {fast_threshold: 8}\n"
                                      "rrxio: {radar: {estimate_extrinsics: true}}\n"));
  const OdometryConfig rio = applied(o, "rio");
  EXPECT_EQ(rio.estimator.filter.max_features, 30);
  EXPECT_EQ(rio.radar.doppler.noise_variance, 0.01);
  EXPECT_EQ(rio.estimator.vision.fast_threshold, VisionConfig().fast_threshold);
  EXPECT_FALSE(rio.estimator.vision.enabled);  // the preset stays where not overridden
  const OdometryConfig radvio = applied(o, "radvio");
  EXPECT_EQ(radvio.estimator.filter.max_features, 12);  // its own map wins
  EXPECT_EQ(radvio.estimator.vision.fast_threshold, 8);
  EXPECT_EQ(radvio.radar.doppler.noise_variance, 0.01);
  const OdometryConfig rrxio = applied(o, "rrxio");
  EXPECT_TRUE(rrxio.radar.estimate_extrinsics);
  EXPECT_TRUE(rrxio.estimator.filter.radar_block);  // the filter layout follows
  EXPECT_EQ(rrxio.estimator.filter.max_features, 30);
}

TEST(OdometryOverrides, NoneLeaveTheConfigurationAlone) {
  OdometryConfig c = OdometryConfig::preset("radvio");
  c.radar.doppler.noise_variance = 0.02;  // as the harness sets it
  applyOdometryOverrides(OdometryOverrides{}, c);
  EXPECT_EQ(c.radar.doppler.noise_variance, 0.02);
  EXPECT_EQ(c.estimator.filter.max_features,
            OdometryConfig::preset("radvio").estimator.filter.max_features);
}

TEST(OdometryOverrides, BadKeysAndTypesNameFileLineAndKey) {
  const std::string type =
      errorOf("type.yaml", "max_features: 30\nradvio:\n  vision: {fast_threshold: x}\n");
  EXPECT_NE(type.find("type.yaml:3:"), std::string::npos) << type;
  EXPECT_NE(type.find("'radvio.vision.fast_threshold' expected an integer"), std::string::npos)
      << type;
  const std::string key = errorOf("key.yaml", "radar:\n  doppler: {noise_varianse: 0.01}\n");
  EXPECT_NE(key.find("key.yaml:2:"), std::string::npos) << key;
  EXPECT_NE(key.find("'radar.doppler.noise_varianse' is not a known key"), std::string::npos)
      << key;
  // a configuration's own map is checked even when that configuration is not built
  const std::string own = errorOf("own.yaml", "vio: {max_features: 500}\n");
  EXPECT_NE(own.find("own.yaml:1:"), std::string::npos) << own;
  EXPECT_NE(own.find("vio.max_features"), std::string::npos) << own;
  // the configuration is the one being built
  EXPECT_NE(errorOf("configuration.yaml", "configuration: rio\n")
                .find("'configuration' is not a known key"),
            std::string::npos);
  EXPECT_NE(errorOf("range.yaml", "radar: {doppler: {noise_variance: -1}}\n").find("range.yaml:1:"),
            std::string::npos);
  try {
    loadOdometryOverrides("no/such/overrides.yaml");
    FAIL() << "expected an error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/overrides.yaml"), std::string::npos);
  }
}

// Values that once switched a configuration off or ran without end are refused with their range.
TEST(OdometryOverrides, ValuesThatSwitchAConfigurationOffAreRefusedWithTheirRange) {
  const std::pair<const char*, const char*> cases[] = {
      {"imu_only_step_s: 1e-12\n", "'imu_only_step_s' must be a number in [0.0001, 1]"},
      {"imu_only_step_s: 1e300\n", "'imu_only_step_s' must be a number in [0.0001, 1]"},
      {"max_measurement_latency_s: 1e9\n",
       "'max_measurement_latency_s' must be a number in [0, 10]"},
      {"camera: {width: 100000}\n", "'camera.width' must be an integer in [1, 8192]"},
      {"vision: {border_px: 1e9}\n", "'vision.border_px' must be a number in [0, 1000]"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string e = errorOf("bounds.yaml", text);
    EXPECT_NE(e.find(expected), std::string::npos) << text << " -> " << e;
  }
  // a border that leaves no pixel of the configured image is refused when the estimator is built
  EstimatorConfig c = OdometryConfig::preset("vio").estimator;
  c.camera.width = 240;
  c.camera.height = 180;
  c.vision.border_px = 90;
  try {
    c.validate();
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vision.border_px (90) must leave pixels inside the "
                                         "240x180 image: < 90"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rvio::estimator::radar
