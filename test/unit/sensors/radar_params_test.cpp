// Tests for sensors/src/radar/radar_params.cpp, the radar parameters: the chirp-table defaults,
// YAML round trip, clear errors for bad settings.
#include "rvio/sensors/radar/radar_params.h"

#include <gtest/gtest.h>

namespace rvio::sensors {
namespace {

using config::ConfigError;
using config::Diagnostics;
using config::MapReader;

RadarParams readYaml(const std::string& text) {
  Diagnostics diag("radar.yaml");
  const YAML::Node root = config::parseYamlString(text, diag);
  MapReader top(root, "", diag);
  MapReader radar = top.map("radar");
  RadarParams p;
  p.read(radar);
  radar.finish();
  top.finish();
  diag.throwIfAny();
  return p;
}

std::string errorOf(const std::string& text) {
  try {
    readYaml(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RadarParams, DefaultsAreTheChirpTable) {
  const RadarParams p;
  EXPECT_EQ(p.max_range_m, 20.013);
  EXPECT_EQ(p.range_resolution_m, 0.078);
  EXPECT_EQ(p.v_max_mps, 3.995);
  EXPECT_EQ(p.doppler_resolution_mps, 0.133);
  EXPECT_EQ(p.az_resolution_deg, 29.0);
  EXPECT_EQ(p.el_resolution_deg, 29.0);
  EXPECT_EQ(p.fov_az_deg, 120.0);
  EXPECT_EQ(p.fov_el_deg, 120.0);
  EXPECT_EQ(p.rate_hz, 10.0);
  EXPECT_EQ(p.chirp_duration_ms, 18.4);
  EXPECT_NO_THROW(p.validate());
}

TEST(RadarParams, YamlRoundTrip) {
  RadarParams p;
  p.v_max_mps = 7.5;
  p.angle_fft_bins = 32;
  p.multipath_ghosts = true;
  p.snr_threshold_db = 9.25;
  const RadarParams q = readYaml("radar:\n" + p.toYaml(2));
  EXPECT_EQ(q.toYaml(), p.toYaml());
  EXPECT_EQ(q.v_max_mps, 7.5);
  EXPECT_EQ(q.angle_fft_bins, 32);
  EXPECT_TRUE(q.multipath_ghosts);
}

TEST(RadarParams, BadSettingsGetAClearError) {
  const std::string vmax = errorOf("radar:\n  v_max_mps: 0\n");
  EXPECT_NE(vmax.find("radar.yaml:2:"), std::string::npos) << vmax;
  EXPECT_NE(vmax.find("radar.v_max_mps"), std::string::npos) << vmax;
  EXPECT_NE(vmax.find("got 0"), std::string::npos) << vmax;
  EXPECT_NE(errorOf("radar:\n  v_max_mps: -3\n").find("radar.v_max_mps"), std::string::npos);
  EXPECT_NE(errorOf("radar:\n  range_resolution_m: 0\n").find("radar.range_resolution_m"),
            std::string::npos);
  EXPECT_NE(errorOf("radar:\n  doppler_resolution_mps: -0.1\n").find("doppler_resolution_mps"),
            std::string::npos);
  EXPECT_NE(errorOf("radar:\n  az_resolution_deg: 0\n").find("az_resolution_deg"),
            std::string::npos);
  EXPECT_NE(errorOf("radar:\n  fov_az_deg: 180\n").find("radar.fov_az_deg"), std::string::npos);
  EXPECT_NE(errorOf("radar:\n  fov_el_deg: 0\n").find("radar.fov_el_deg"), std::string::npos);
  EXPECT_NE(errorOf("radar:\n  fov_el_deg: 200\n").find("(0, 180)"), std::string::npos);
  EXPECT_NE(errorOf("radar:\n  min_range_m: 30\n").find("must be < max_range_m"),
            std::string::npos);
  EXPECT_NE(errorOf("radar:\n  v_max: 3\n").find("'radar.v_max' is not a known key"),
            std::string::npos);
  EXPECT_NE(errorOf("radar:\n  max_points: many\n").find("expected an integer"), std::string::npos);
  // two problems, both reported
  const std::string both = errorOf("radar:\n  v_max_mps: 0\n  fov_az_deg: -1\n");
  EXPECT_NE(both.find("v_max_mps"), std::string::npos);
  EXPECT_NE(both.find("fov_az_deg"), std::string::npos);
  EXPECT_EQ(errorOf("radar:\n  v_max_mps: 4.2\n"), "");
}

TEST(RadarParams, StatedDopplerNoiseGivesTheHarnessVariance) {
  const RadarParams p;
  ASSERT_TRUE(p.doppler_noise_std_mps);
  EXPECT_EQ(*p.doppler_noise_std_mps * *p.doppler_noise_std_mps, 0.02);  // exactly, see the header
  RadarParams q;
  q.doppler_noise_std_mps = 0.25;
  EXPECT_EQ(readYaml("radar:\n" + q.toYaml(2)).doppler_noise_std_mps, 0.25);
  q.doppler_noise_std_mps.reset();  // not stated: no key written
  EXPECT_EQ(q.toYaml().find("doppler_noise_std_mps"), std::string::npos);
  const std::string bad = errorOf("radar:\n  doppler_noise_std_mps: 0\n");
  EXPECT_NE(bad.find("radar.yaml:2:"), std::string::npos) << bad;
  EXPECT_NE(bad.find("radar.doppler_noise_std_mps"), std::string::npos) << bad;
  q.doppler_noise_std_mps = -1.0;
  EXPECT_THROW(q.validate(), std::invalid_argument);
}

TEST(RadarParams, ValidateNamesTheKey) {
  RadarParams p;
  p.fov_az_deg = 180.0;
  try {
    p.validate();
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fov_az_deg"), std::string::npos) << e.what();
  }
  RadarParams q;
  q.doppler_resolution_mps = 0.0;
  EXPECT_THROW(q.validate(), std::invalid_argument);
  RadarParams r;
  r.v_max_mps = std::nan("");
  EXPECT_THROW(r.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace rvio::sensors
