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

RunResult run(const test::SyntheticRadarInertial& world,
              const RadarFusionConfig& rc,
              const SensorExtrinsics& radar_prior,
              double duration_s) {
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
  const RunResult r = run(world, RadarFusionConfig::preset("rio"), world.radar, 120.0);
  std::printf("rio: path %.1f m, final error %.3f m (%.2f %%), accepted %ld gated %ld\n",
              r.path_length_m,
              r.final_error_m,
              100.0 * r.final_error_m / r.path_length_m,
              r.counters.points_accepted,
              r.counters.points_gated);
  EXPECT_GT(r.path_length_m, 200.0);
  EXPECT_LT(r.final_error_m / r.path_length_m, 0.01);
  EXPECT_LT(r.counters.points_gated, r.counters.points_accepted / 20);
  EXPECT_LT(r.final_rotation_error_deg, 1.0);
}

TEST(RadarInertialRun, RrxioVelocityUpdatesWorkOnTheSameStream) {
  test::SyntheticRadarInertial world(22);
  world.outlier_share = 0.2;
  const RunResult r = run(world, RadarFusionConfig::preset("rrxio"), world.radar, 60.0);
  std::printf("rrxio: path %.1f m, final error %.3f m (%.2f %%), velocity updates %ld/%ld\n",
              r.path_length_m,
              r.final_error_m,
              100.0 * r.final_error_m / r.path_length_m,
              r.counters.velocity_updates_accepted,
              r.counters.scans);
  EXPECT_GT(r.counters.velocity_updates_accepted, r.counters.scans * 9 / 10);
  EXPECT_LT(r.final_error_m / r.path_length_m, 0.01);
}

// A faster, more agile run (up to ~4.5 m/s, 0.3 rad/s yaw) with the rotation prior of q_BR
// turned by 80° about the radar y axis; the default covariances (σ_θ ≈ 5.7°). Needs the gate
// lock-out recovery of doppler_update.h: without it every point is gated and it never converges.
// The synthetic radar does not wrap its Doppler, so the recovery's aliasing guard is off (v_max
// unknown); with a wrapping radar above its limit the guard leaves it to the plain gate.
TEST(RadarInertialRun, RadarRotationConvergesFromEightyDegreesAboutRadarY) {
  int converged = 0, seeds = 0;
  for (uint64_t seed = 23; seed <= 30; ++seed, ++seeds) {
    test::SyntheticRadarInertial world(seed);
    world.speed_scale = 1.5;
    SensorExtrinsics prior = world.radar;
    prior.q_BS = world.radar.q_BS * expQuat(Vec3(0.0, 80.0 * M_PI / 180.0, 0.0));
    RadarFusionConfig rio = RadarFusionConfig::preset("rio");
    rio.doppler.max_unambiguous_speed_mps = 0.0;
    const RunResult r = run(world, rio, prior, 90.0);
    ASSERT_FALSE(r.rotation_error_deg.empty());
    EXPECT_GT(r.rotation_error_deg.front().second, 40.0);  // it really started far off
    std::printf("seed %2lu: radar rotation error (deg) at t = 0.5, 5, 10, 20, 30, 45, 60, 90 s:",
                static_cast<unsigned long>(seed));
    for (const auto& [t, e] : r.rotation_error_deg) {
      const int ds = static_cast<int>(std::lround(t * 10));
      if (ds == 5 || ds == 50 || ds == 100 || ds == 200 || ds == 300 || ds == 450 || ds == 600) {
        std::printf(" %.2f", e);
      }
    }
    std::printf(" %.2f (extrinsics held in %ld of %ld scans)\n", r.final_rotation_error_deg,
                r.counters.scans_extrinsics_held, r.counters.scans);
    EXPECT_LT(r.final_rotation_error_deg, 5.0) << "seed " << seed;
    converged += r.final_rotation_error_deg < 2.0;
    if (seed == 23) {
      RadarFusionConfig plain = rio;
      plain.doppler.gate_recovery = false;
      const RunResult p = run(world, plain, prior, 30.0);
      std::printf("seed 23 without the lock-out recovery: %.1f deg after 30 s\n",
                  p.final_rotation_error_deg);
      EXPECT_GT(p.final_rotation_error_deg, 20.0);
    }
  }
  EXPECT_GE(converged, seeds - 2) << "seeds within 2 deg after 90 s";
}

}  // namespace
}  // namespace rvio::estimator::radar
