// A radar without a hardware trigger stamps a scan when its point list is sent, so the stamp lags
// the chirp by a time that grows with the number of points (a failure users of x_rio report,
// rio #17). On the synthetic radar-inertial world (no simulator), rio fed such late stamps must
// survive: the Doppler points that no longer fit are counted as gated, and the position stays
// finite and bounded, never a NaN or a blow-up.
#include <gtest/gtest.h>

#include <cstdio>

#include "rvio/estimator/filter.h"
#include "rvio/estimator/radar/radar_fusion.h"
#include "support/synthetic_radar_inertial.h"

namespace rvio::estimator::radar {
namespace {

struct LateRun {
  double worst_error_m = 0.0;
  bool finite = true;
  RadarCounters counters;
};

// rio over `seconds`, each scan stamped `lag_per_point_ns` × its points late.
LateRun rioWithLateStamps(const test::SyntheticRadarInertial& world, TimeNs lag_per_point_ns,
                          double seconds) {
  FilterConfig filter_config;
  filter_config.max_features = 0;
  const RadarFusionConfig radar_config = RadarFusionConfig::preset("rio");
  filter_config.radar_block = radar_config.estimate_extrinsics;
  filter_config.radar = world.radar;
  Filter filter(filter_config);
  ImuBuffer imu;
  for (uint64_t k = 0; k <= static_cast<uint64_t>((seconds + 1.0) * world.imu_rate_hz); ++k) {
    imu.push(world.imu(k));
  }
  filter.initialize(0, world.imu(0).acc_B);
  RadarFusion fusion(radar_config, world.radar);
  LateRun out;
  for (uint64_t k = 1; k <= static_cast<uint64_t>(seconds * world.radar_rate_hz); ++k) {
    RadarScan scan = world.scan(k);
    scan.t_ns += lag_per_point_ns * static_cast<TimeNs>(scan.points.size());
    const TimeNs t = fusion.measurementTime(scan);
    if (!filter.propagateTo(imu, t)) break;
    fusion.update(filter.state(), scan, imu.interpolate(t).gyr_B);
    const Eigen::Vector3d p = filter.state().nav.p_IB_I;
    out.finite = out.finite && p.allFinite() && filter.state().P.allFinite();
    if (!out.finite) break;
    out.worst_error_m = std::max(out.worst_error_m, (p - world.position(nsToSeconds(t))).norm());
  }
  out.counters = fusion.counters();
  return out;
}

TEST(RadarTimeOffset, StampsLateByScanSizeAreSurvivedWithTheMisfitsCounted) {
  const test::SyntheticRadarInertial world(33);
  const LateRun on_time = rioWithLateStamps(world, 0, 60.0);
  // 1 ms per point: up to 30 ms late, longer than the 18.4 ms chirp
  const LateRun late = rioWithLateStamps(world, 1'000'000, 60.0);
  std::printf("on time: worst %.2f m, gated %ld of %ld; late: worst %.2f m, gated %ld of %ld\n",
              on_time.worst_error_m, on_time.counters.points_gated, on_time.counters.points,
              late.worst_error_m, late.counters.points_gated, late.counters.points);
  ASSERT_TRUE(on_time.finite);
  ASSERT_TRUE(late.finite) << "a NaN state from late radar stamps";
  EXPECT_GT(late.counters.scans, 500);
  EXPECT_GE(late.counters.points_gated, on_time.counters.points_gated);
  EXPECT_LT(late.worst_error_m, 20.0) << "bounded, not a blow-up";
}

}  // namespace
}  // namespace rvio::estimator::radar
