// The four configurations by name through Odometry: preset settings, YAML, and a
// synthetic radar-inertial stream fed as messages (rio fuses it, vio ignores the radar, rrxio
// fuses velocities, radvio's depth hook is installed).
#include "rvio/estimator/odometry.h"

#include <gtest/gtest.h>

#include "support/synthetic_radar_inertial.h"

namespace rvio::estimator::radar {
namespace {

TEST(Configurations, PresetsDifferOnlyInTheirSwitches) {
  const OdometryConfig rio = OdometryConfig::preset("rio");
  const OdometryConfig vio = OdometryConfig::preset("vio");
  const OdometryConfig radvio = OdometryConfig::preset("radvio");
  const OdometryConfig rrxio = OdometryConfig::preset("rrxio");
  EXPECT_FALSE(rio.estimator.vision.enabled);
  EXPECT_TRUE(vio.estimator.vision.enabled && radvio.estimator.vision.enabled &&
              rrxio.estimator.vision.enabled);
  EXPECT_TRUE(rio.estimator.filter.radar_block);
  EXPECT_FALSE(vio.estimator.filter.radar_block);
  EXPECT_TRUE(radvio.estimator.filter.radar_block);
  EXPECT_FALSE(rrxio.estimator.filter.radar_block);  // extrinsics fixed
  EXPECT_EQ(radvio.radar.mode, RadarMode::kDopplerPerPoint);
  EXPECT_EQ(rrxio.radar.mode, RadarMode::kEgoVelocity);
  EXPECT_EQ(vio.radar.mode, RadarMode::kOff);
  EXPECT_TRUE(radvio.radar.voxel_depth_init);
  // the shared settings are the same
  EXPECT_EQ(rio.estimator.filter.max_features, rrxio.estimator.filter.max_features);
  EXPECT_DOUBLE_EQ(vio.estimator.filter.init.vel, radvio.estimator.filter.init.vel);
  EXPECT_THROW(OdometryConfig::preset("msckf"), std::invalid_argument);
}

TEST(Configurations, YamlPicksThePresetThenOverrides) {
  config::Diagnostics diag("odometry.yaml");
  const YAML::Node root = config::parseYamlString(
      "configuration: rrxio\nmax_features: 12\nradar:\n  ego_velocity:\n    use_odr: false\n",
      diag);
  OdometryConfig c;
  config::MapReader r(root, "", diag);
  readOdometryConfig(r, c);
  ASSERT_TRUE(diag.ok()) << diag.issues().front().str();
  EXPECT_EQ(c.name, "rrxio");
  EXPECT_EQ(c.radar.mode, RadarMode::kEgoVelocity);
  EXPECT_FALSE(c.radar.ego_velocity.use_odr);
  EXPECT_EQ(c.estimator.filter.max_features, 12);
  EXPECT_FALSE(c.estimator.filter.radar_block);

  config::Diagnostics bad("odometry.yaml");
  const YAML::Node broken =
      config::parseYamlString("configuration: ekf\nradar:\n  doppler:\n    gate: 3\n", bad);
  OdometryConfig d;
  config::MapReader rb(broken, "", bad);
  readOdometryConfig(rb, d);
  ASSERT_EQ(bad.issues().size(), 2u);
  EXPECT_NE(bad.issues()[0].str().find("configuration"), std::string::npos);
  EXPECT_NE(bad.issues()[1].str().find("radar.doppler.gate"), std::string::npos);
}

// Feeds the synthetic stream as messages; returns the final position error and the health.
struct StreamResult {
  double error_m = 0.0;
  double path_m = 0.0;
  Health health;
  RadarCounters radar;
};

StreamResult feed(const std::string& name, double duration_s) {
  test::SyntheticRadarInertial world(31);
  OdometryConfig config = OdometryConfig::preset(name);
  config.estimator.filter.radar = world.radar;
  Odometry odo(config);
  const uint64_t n_imu = static_cast<uint64_t>(duration_s * world.imu_rate_hz);
  uint64_t next_scan = 1;
  StreamResult out;
  Eigen::Vector3d last = world.position(0.0);
  for (uint64_t k = 0; k <= n_imu; ++k) {
    const ImuSample s = world.imu(k);
    odo.addImu(s);
    // a scan is delivered once its frame has ended (stamp + chirp)
    while (true) {
      const RadarScan scan = world.scan(next_scan);
      if (scan.t_ns + scan.chirp_duration_ns > s.t_ns) break;
      odo.addRadar(scan);
      ++next_scan;
    }
    const double t = nsToSeconds(s.t_ns);
    out.path_m += (world.position(t) - last).norm();
    last = world.position(t);
  }
  const auto& est = odo.latest();
  EXPECT_TRUE(est.has_value());
  if (est) out.error_m = (est->p_IB_I - world.position(nsToSeconds(est->t_ns))).norm();
  out.health = odo.health();
  out.radar = odo.radarUpdate().counters();
  return out;
}

TEST(Configurations, RioThroughTheFacadeKeepsDriftSmall) {
  const StreamResult r = feed("rio", 40.0);
  std::printf("rio via Odometry: path %.1f m, error %.3f m, scans processed %ld\n",
              r.path_m,
              r.error_m,
              static_cast<long>(r.health.radar_processed));
  EXPECT_FALSE(r.health.diverged) << r.health.diverged_reason;
  EXPECT_GT(r.health.radar_processed, 390);
  EXPECT_LT(r.error_m / r.path_m, 0.01);
}

TEST(Configurations, VioIgnoresTheRadarAndRrxioFusesVelocities) {
  const StreamResult vio = feed("vio", 5.0);
  EXPECT_EQ(vio.health.radar_processed, 0);
  EXPECT_EQ(vio.radar.scans, 0);
  const StreamResult rrxio = feed("rrxio", 20.0);
  EXPECT_FALSE(rrxio.health.diverged);
  EXPECT_GT(rrxio.radar.velocity_updates_accepted, 190);
  EXPECT_LT(rrxio.error_m / rrxio.path_m, 0.01);
}

}  // namespace
}  // namespace rvio::estimator::radar
