// Tests for sim/src/pipeline/estimator_run.cpp: what the harness gives each configuration's
// estimator (harnessOdometryConfig, configuration_run.h): the radar's stated Doppler noise and
// Doppler limit, the calibration, then --estimator-config overrides.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rvio/sim/pipeline/configuration_run.h"
#include "support/dataset_fixture.h"

namespace rvio::sim {
namespace {

using estimator::OdometryConfig;

EstimatorSettings withOverrides(const std::string& name, const std::string& text) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/harness_odometry_config";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + name) << text;
  EstimatorSettings s;
  s.overrides = estimator::loadOdometryOverrides(dir + "/" + name);
  return s;
}

// Each of the four configurations.
class HarnessOdometryConfigOf : public ::testing::TestWithParam<const char*> {};

TEST_P(HarnessOdometryConfigOf, DopplerNoiseAndLimitComeFromTheRadar) {
  const char* name = GetParam();
  DatasetCalibration c = test_support::calibration();
  c.radar->v_max_mps = 5.5;
  c.radar->az_resolution_deg = 25.0;
  c.radar->el_resolution_deg = 31.0;
  const OdometryConfig o = harnessOdometryConfig(name, c, {});
  EXPECT_EQ(o.radar.doppler.noise_variance, 0.02);  // the simulated sensor's σ², exactly
  EXPECT_EQ(o.radar.doppler.max_unambiguous_speed_mps, 5.5);
  EXPECT_EQ(o.radar.doppler.angular_resolution_deg, 31.0);  // the coarser axis
  EXPECT_EQ(o.estimator.camera.fx, c.camera->fx);
  EXPECT_TRUE(o.estimator.filter.camera.p_BS_B.isApprox(c.T_BC.p_BS_B));
  EXPECT_TRUE(o.estimator.filter.radar.q_BS.isApprox(c.T_BR.q_BS));
  // everything else is the preset's
  const OdometryConfig preset = OdometryConfig::preset(name);
  EXPECT_EQ(o.estimator.filter.max_features, preset.estimator.filter.max_features);
  EXPECT_EQ(o.estimator.filter.radar_block, preset.estimator.filter.radar_block);
  EXPECT_EQ(o.radar.doppler.chi2_gate, preset.radar.doppler.chi2_gate);
}

INSTANTIATE_TEST_SUITE_P(Presets,
                         HarnessOdometryConfigOf,
                         ::testing::Values("rio", "vio", "radvio", "rrxio"),
                         [](const auto& info) { return std::string(info.param); });

TEST(HarnessOdometryConfig, StatedDopplerNoiseGivesTheVariance) {
  DatasetCalibration c = test_support::calibration();
  c.radar->doppler_noise_std_mps = 0.3;
  EXPECT_DOUBLE_EQ(harnessOdometryConfig("rio", c, {}).radar.doppler.noise_variance, 0.09);
}

TEST(HarnessOdometryConfig, UnstatedNoiseKeepsTheEstimatorDefault) {
  DatasetCalibration c = test_support::calibration();
  c.radar->doppler_noise_std_mps.reset();  // a real recording without the key
  EXPECT_EQ(harnessOdometryConfig("radvio", c, {}).radar.doppler.noise_variance,
            estimator::radar::DopplerUpdateConfig().noise_variance);
  EXPECT_EQ(estimator::radar::DopplerUpdateConfig().noise_variance, 0.002);
}

TEST(HarnessOdometryConfig, OverridesWinOverTheHarness) {
  const EstimatorSettings s =
      withOverrides("overrides.yaml",
                    "max_features: 7\n"
                    "radar: {doppler: {noise_variance: 0.005}}\n"
                    "rio: {radar: {doppler: {max_unambiguous_speed_mps: 3.0}}}\n");
  const DatasetCalibration c = test_support::calibration();
  const OdometryConfig rio = harnessOdometryConfig("rio", c, s);
  EXPECT_EQ(rio.estimator.filter.max_features, 7);
  EXPECT_EQ(rio.radar.doppler.noise_variance, 0.005);
  EXPECT_EQ(rio.radar.doppler.max_unambiguous_speed_mps, 3.0);
  const OdometryConfig radvio = harnessOdometryConfig("radvio", c, s);
  EXPECT_EQ(radvio.estimator.filter.max_features, 7);
  EXPECT_EQ(radvio.radar.doppler.max_unambiguous_speed_mps, c.radar->v_max_mps);  // rio's only
  EXPECT_EQ(radvio.estimator.camera.fx, c.camera->fx);  // the calibration stays
}

}  // namespace
}  // namespace rvio::sim
