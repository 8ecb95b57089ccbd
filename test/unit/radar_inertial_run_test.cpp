// Radar-inertial runs on synthetic data (no simulator): the rio configuration keeps position
// drift small, rrxio's loosely coupled velocity works on the same stream, and the online radar
// extrinsics converge from a rotation prior 80° off about the radar y axis.
#include <gtest/gtest.h>

#include <cstdio>

#include "rvio/estimator/filter.h"
#include "rvio/estimator/math/so3.h"
#include "rvio/estimator/radar/radar_fusion.h"
#include "support/synthetic_radar_inertial.h"

namespace rvio::estimator::radar {
namespace {

struct RunResult {
  double final_error_m = 0.0;
  double path_length_m = 0.0;
  double final_rotation_error_deg = 0.0;
  std::vector<std::pair<double, double>> rotation_error_deg;  ///< (t, error) every 0.5 s
  RadarCounters counters;
};

double rotationErrorDeg(const Quat& a, const Quat& b) {
  return logQuat(a.conjugate() * b).norm() * 180.0 / M_PI;
}

RunResult run(const test::SyntheticRadarInertial& world, const std::string& preset,
              const SensorExtrinsics& radar_prior, double duration_s) {
  const RadarFusionConfig rc = RadarFusionConfig::preset(preset);
  FilterConfig fc;
  fc.max_features = 0;
  fc.radar_block = rc.estimate_extrinsics;
  fc.radar = radar_prior;
  Filter filter(fc);
  ImuBuffer imu;
  const uint64_t n_imu = static_cast<uint64_t>((duration_s + 0.5) * world.imu_rate_hz);
  for (uint64_t k = 0; k <= n_imu; ++k) imu.push(world.imu(k));
  filter.initialize(0, world.imu(0).acc_B);
  RadarFusion fusion(rc, radar_prior);

  RunResult out;
  Eigen::Vector3d last = world.position(0.0);
  const int n_scans = static_cast<int>(duration_s * world.radar_rate_hz);
  for (int k = 1; k <= n_scans; ++k) {
    const RadarScan scan = world.scan(static_cast<uint64_t>(k));
    const TimeNs t = fusion.measurementTime(scan);
    EXPECT_TRUE(filter.propagateTo(imu, t));
    fusion.update(filter.state(), scan, imu.interpolate(t).gyr_B);
    const double ts = nsToSeconds(t);
    out.path_length_m += (world.position(ts) - last).norm();
    last = world.position(ts);
    if (k % 5 == 0 && filter.state().layout.has_radar) {
      out.rotation_error_deg.emplace_back(
          ts, rotationErrorDeg(filter.state().radar.q_BS, world.radar.q_BS));
    }
    out.final_error_m = (filter.state().nav.p_IB_I - world.position(ts)).norm();
  }
  if (filter.state().layout.has_radar) {
    out.final_rotation_error_deg = rotationErrorDeg(filter.state().radar.q_BS, world.radar.q_BS);
  }
  out.counters = fusion.counters();
  return out;
}

TEST(RadarInertialRun, RioKeepsDriftSmall) {
  const test::SyntheticRadarInertial world(21);
  const RunResult r = run(world, "rio", world.radar, 60.0);
  std::printf("rio: path %.1f m, final error %.3f m (%.2f %%), accepted %ld gated %ld\n",
              r.path_length_m, r.final_error_m, 100.0 * r.final_error_m / r.path_length_m,
              r.counters.points_accepted, r.counters.points_gated);
  EXPECT_GT(r.path_length_m, 100.0);
  EXPECT_LT(r.final_error_m / r.path_length_m, 0.01);
  EXPECT_LT(r.counters.points_gated, r.counters.points_accepted / 20);
  EXPECT_LT(r.final_rotation_error_deg, 2.0);
}

TEST(RadarInertialRun, RrxioVelocityUpdatesWorkOnTheSameStream) {
  test::SyntheticRadarInertial world(22);
  world.outlier_share = 0.2;
  const RunResult r = run(world, "rrxio", world.radar, 60.0);
  std::printf("rrxio: path %.1f m, final error %.3f m (%.2f %%), velocity updates %ld/%ld\n",
              r.path_length_m, r.final_error_m, 100.0 * r.final_error_m / r.path_length_m,
              r.counters.velocity_updates_accepted, r.counters.scans);
  EXPECT_GT(r.counters.velocity_updates_accepted, r.counters.scans * 9 / 10);
  EXPECT_LT(r.final_error_m / r.path_length_m, 0.02);
}

TEST(RadarInertialRun, RadarRotationConvergesFromEightyDegreesAboutRadarY) {
  const test::SyntheticRadarInertial world(23);
  SensorExtrinsics prior = world.radar;
  prior.q_BS = world.radar.q_BS * expQuat(Vec3(0.0, 80.0 * M_PI / 180.0, 0.0));
  const RunResult r = run(world, "rio", prior, 60.0);
  std::printf("radar rotation error (deg) over time, prior 80 deg about radar y:\n");
  for (const auto& [t, e] : r.rotation_error_deg) {
    if (static_cast<int>(std::round(t * 10)) % 20 == 0) std::printf("  t=%5.1f s  %7.3f\n", t, e);
  }
  std::printf("  final %.3f deg\n", r.final_rotation_error_deg);
  ASSERT_FALSE(r.rotation_error_deg.empty());
  EXPECT_GT(r.rotation_error_deg.front().second, 40.0);  // it really started far off
  EXPECT_LT(r.final_rotation_error_deg, 2.0);
}

}  // namespace
}  // namespace rvio::estimator::radar
