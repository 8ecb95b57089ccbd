// Tests for estimator/src/radar/radar_fusion.cpp, RadarFusion: the four configurations by name, the
// radar YAML section, a one/two-point scan that still informs radvio but is rejected by rrxio's
// ego-velocity, voxel insertion after a Doppler update and the lock-out recovery of a wrong state.
#include "rvio/estimator/radar/radar_fusion.h"

#include <gtest/gtest.h>

#include "rvio/estimator/math/so3.h"

namespace rvio::estimator::radar {
namespace {

FilterState movingState(bool radar_block) {
  FilterState x(StateLayout(0, radar_block));
  x.P = Eigen::MatrixXd::Identity(x.layout.dim(), x.layout.dim()) * 1e-6;
  x.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel) = Mat3::Identity() * 0.25;
  x.nav.v_B = Vec3(2.0, 0.3, -0.1);
  x.nav.p_IB_I = Vec3(4.0, -2.0, 1.5);
  x.nav.q_IB = expQuat(Vec3(0.0, 0.0, 0.7));
  return x;
}

RadarPoint consistentPoint(const FilterState& x, const Vec3& p_R) {
  RadarPoint p;
  p.p_R = p_R;
  p.snr_db = 20.0;
  p.v_r = -p_R.normalized().dot(x.radar.q_BS.conjugate() * x.nav.v_B);
  return p;
}

TEST(RadarFusionConfig, PresetsByName) {
  const RadarFusionConfig radvio = RadarFusionConfig::preset("radvio");
  EXPECT_EQ(radvio.mode, RadarMode::kDopplerPerPoint);
  EXPECT_TRUE(radvio.estimate_extrinsics);
  EXPECT_TRUE(radvio.voxel_depth_init);
  EXPECT_DOUBLE_EQ(radvio.doppler.noise_variance, 0.002);
  EXPECT_DOUBLE_EQ(radvio.doppler.chi2_gate, 6.63);
  EXPECT_EQ(RadarFusionConfig::preset("rio").mode, RadarMode::kDopplerPerPoint);
  EXPECT_EQ(RadarFusionConfig::preset("vio").mode, RadarMode::kOff);
  const RadarFusionConfig rrxio = RadarFusionConfig::preset("rrxio");
  EXPECT_EQ(rrxio.mode, RadarMode::kEgoVelocity);
  EXPECT_FALSE(rrxio.estimate_extrinsics);
  EXPECT_DOUBLE_EQ(rrxio.velocity_chi2_gate, 9.0);
  try {
    RadarFusionConfig::preset("rovio");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rio, vio, radvio, rrxio"), std::string::npos);
  }
}

TEST(RadarFusionConfig, ReadsYamlInDegreesAndRejectsUnknownKeys) {
  config::Diagnostics diag("radar.yaml");
  const YAML::Node root = config::parseYamlString(
      "mode: ego_velocity\ndoppler:\n  azimuth_max_deg: 45\n  noise_variance: 0.02\n"
      "  gate_recovery: false\n  max_unambiguous_speed_mps: 8.5\n  angular_resolution_deg: 29\n"
      "extrinsics_excitation: {min_bearing_spread: 0.1, window_scans: 4}\n"
      "voxel_map:\n  leaf_m: 0.5\n",
      diag);
  RadarFusionConfig c;
  config::MapReader r(root, "", diag);
  readRadarFusionConfig(r, c);
  r.finish();
  ASSERT_TRUE(diag.ok()) << diag.issues().front().str();
  EXPECT_EQ(c.mode, RadarMode::kEgoVelocity);
  EXPECT_NEAR(c.doppler.filter.azimuth_max_rad, M_PI / 4, 1e-12);
  EXPECT_DOUBLE_EQ(c.doppler.noise_variance, 0.02);
  EXPECT_FALSE(c.doppler.gate_recovery);
  EXPECT_DOUBLE_EQ(c.doppler.max_unambiguous_speed_mps, 8.5);
  EXPECT_DOUBLE_EQ(c.doppler.angular_resolution_deg, 29.0);
  EXPECT_DOUBLE_EQ(c.extrinsics_excitation.min_bearing_spread, 0.1);
  EXPECT_EQ(c.extrinsics_excitation.window_scans, 4);
  EXPECT_DOUBLE_EQ(c.voxel_map.leaf_m, 0.5);

  config::Diagnostics bad("radar.yaml");
  const YAML::Node broken = config::parseYamlString(
      "mode: lidar\ndoppler:\n  azimuth_max_rad: 1.0\n  noise_variance: -1\n"
      "extrinsics_excitation: {min_bearing_spread: 2}\n",
      bad);
  config::MapReader rb(broken, "radar", bad);
  readRadarFusionConfig(rb, c);
  rb.finish();
  ASSERT_EQ(bad.issues().size(), 4u);
  std::string all;
  for (const auto& issue : bad.issues()) all += issue.str() + "\n";
  EXPECT_NE(all.find("radar.mode"), std::string::npos) << all;
  EXPECT_NE(all.find("azimuth_max_rad"), std::string::npos) << all;
  EXPECT_NE(all.find("radar.doppler.noise_variance"), std::string::npos) << all;
  EXPECT_NE(all.find("radar.extrinsics_excitation.min_bearing_spread"), std::string::npos) << all;
}

// A scan of one or of two points.
class RadarFusionSparseScan : public ::testing::TestWithParam<int> {};

TEST_P(RadarFusionSparseScan, StillUpdatesRadvioButRrxioRejectsIt) {
  const int n = GetParam();
  RadarScan scan;
  FilterState truth = movingState(true);
  scan.points.push_back(consistentPoint(truth, Vec3(6.0, 1.0, 0.2)));
  if (n == 2) scan.points.push_back(consistentPoint(truth, Vec3(5.0, -2.0, -0.5)));

  FilterState radvio = truth;
  radvio.nav.v_B += Vec3(0.2, -0.1, 0.05);  // a prior velocity error the points can reduce
  RadarFusion radvio_fusion(RadarFusionConfig::preset("radvio"), truth.radar);
  const Mat3 before = radvio.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel);
  const RadarScanReport rep = radvio_fusion.update(radvio, scan, Vec3::Zero());
  EXPECT_EQ(rep.doppler.accepted, n);
  const Mat3 after = radvio.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel);
  for (const RadarPoint& p : scan.points) {
    const Vec3 mu = p.p_R.normalized();
    EXPECT_LT(mu.dot(after * mu), 0.05 * mu.dot(before * mu));
  }

  FilterState rrxio = movingState(false);
  RadarFusion rrxio_fusion(RadarFusionConfig::preset("rrxio"), truth.radar);
  const FilterState rrxio_before = rrxio;
  const RadarScanReport rr = rrxio_fusion.update(rrxio, scan, Vec3::Zero());
  EXPECT_EQ(rr.ego_velocity.status, EgoVelocityStatus::kTooFewPoints);
  EXPECT_FALSE(rr.velocity_update.has_value());
  EXPECT_EQ(rrxio.P, rrxio_before.P);
  EXPECT_EQ(rrxio_fusion.counters().ego_velocity_rejected, 1);
}

INSTANTIATE_TEST_SUITE_P(Points,
                         RadarFusionSparseScan,
                         ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return info.param == 1 ? "OnePoint" : "TwoPoints";
                         });

RadarScan denseScan(const FilterState& truth, int n) {
  RadarScan scan;
  for (int i = 0; i < n; ++i) {
    const double az = (-50.0 + 100.0 * i / n) * M_PI / 180.0;
    const double el = (-30.0 + 60.0 * ((i * 7) % n) / n) * M_PI / 180.0;
    scan.points.push_back(consistentPoint(
        truth,
        (3.0 + 0.2 * i) *
            Vec3(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el))));
  }
  return scan;
}

TEST(RadarFusion, RrxioFusesTheEgoVelocityAsOneThreeDimensionalUpdate) {
  const FilterState truth = movingState(false);
  FilterState x = truth;
  x.nav.v_B += Vec3(0.3, -0.2, 0.1);
  RadarFusion fusion(RadarFusionConfig::preset("rrxio"), truth.radar);
  const RadarScanReport rep = fusion.update(x, denseScan(truth, 30), Vec3::Zero());
  EXPECT_EQ(fusion.lastReport().ego_velocity.inliers, rep.ego_velocity.inliers);
  ASSERT_TRUE(rep.velocity_update.has_value());
  EXPECT_EQ(*rep.velocity_update, UpdateStatus::kAccepted);
  EXPECT_LT((x.nav.v_B - truth.nav.v_B).norm(), 0.15);
  EXPECT_EQ(fusion.voxelMap().voxelCount(), 0u);  // rrxio does not use the range
}

TEST(RadarFusion, RadvioInsertsInliersInTheWorldAndInitialisesDepth) {
  const FilterState truth = movingState(true);
  FilterState x = truth;
  RadarFusion fusion(RadarFusionConfig::preset("radvio"), truth.radar);
  // a wall of points 5 m ahead of the radar (= body, identity extrinsics), 6 x 6 cm spacing
  RadarScan scan;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      scan.points.push_back(consistentPoint(truth, Vec3(5.0, -1.2 + 0.06 * i, -1.2 + 0.06 * j)));
    }
  }
  const RadarScanReport rep = fusion.update(x, scan, Vec3::Zero());
  EXPECT_EQ(rep.doppler.accepted, 1600);
  EXPECT_GT(fusion.voxelMap().pointCount(), 1000u);
  const Vec3 world_point = truth.nav.p_IB_I + truth.nav.q_IB * Vec3(5.0, 0.0, 0.0);
  EXPECT_NE(fusion.voxelMap().find(world_point), nullptr);
  // camera looking along body x (C z = B x, C x = -B y, C y = -B z), 0.1 m ahead of the body
  x.camera.p_BS_B = Vec3(0.1, 0.0, 0.0);
  Mat3 R_BC;
  R_BC << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  x.camera.q_BS = Quat(R_BC);
  const PinholeIntrinsics camera;
  const auto d = fusion.featureDistances({Eigen::Vector2d(camera.cx, camera.cy)}, camera, x);
  ASSERT_TRUE(d[0].has_value());
  EXPECT_NEAR(*d[0], 4.9, 0.25);
}

// `truth` with its radar rotation 30° off and a confident covariance: the gate rejects every point.
FilterState rotatedConfidentState(const FilterState& truth) {
  FilterState x = truth;
  x.radar.q_BS = truth.radar.q_BS * expQuat(Vec3(0.0, 30.0 * M_PI / 180.0, 0.0));
  x.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel) = Mat3::Identity() * 1e-3;
  x.P.block<3, 3>(x.layout.radarAtt(), x.layout.radarAtt()) = Mat3::Identity() * 1e-4;
  return x;
}

TEST(RadarFusion, LockoutRecoveryFusesAConsistentScanTheGateWouldReject) {
  const FilterState truth = movingState(true);
  FilterState x = rotatedConfidentState(truth);
  const RadarScan scan = denseScan(truth, 30);

  RadarFusionConfig plain = RadarFusionConfig::preset("radvio");
  plain.doppler.gate_recovery = false;
  FilterState x_plain = x;
  const int plain_accepted =
      RadarFusion(plain, truth.radar).update(x_plain, scan, Vec3::Zero()).doppler.accepted;
  EXPECT_LT(plain_accepted, 10);

  RadarFusion fusion(RadarFusionConfig::preset("radvio"), truth.radar);
  const RadarScanReport rep = fusion.update(x, scan, Vec3::Zero());
  EXPECT_TRUE(rep.doppler.gate_recovered);
  EXPECT_GT(rep.doppler.accepted, 25);
  // afterwards the state explains the scan; with the plain gate it still does not
  auto rmsResidual = [&](const FilterState& s) {
    double sum = 0.0;
    for (const RadarPoint& p : scan.points) {
      sum += std::pow(dopplerResidual(s, truth.radar, p.p_R.normalized(), p.v_r, Vec3::Zero()), 2);
    }
    return std::sqrt(sum / static_cast<double>(scan.points.size()));
  };
  EXPECT_LT(rmsResidual(x), 0.5 * rmsResidual(x_plain))
      << rmsResidual(x) << " vs plain " << rmsResidual(x_plain);

  // but a scan of random radial speeds (no consistent ego-velocity) is not recovered
  RadarScan garbage = scan;
  for (size_t i = 0; i < garbage.points.size(); ++i) {
    garbage.points[i].v_r = 3.0 * std::sin(7.0 * static_cast<double>(i));
  }
  FilterState x2 = truth;
  x2.P = x.P;
  const RadarScanReport rg = fusion.update(x2, garbage, Vec3::Zero());
  EXPECT_FALSE(rg.doppler.gate_recovered);
}

// The field at 11.2 m/s: a sparse scan of ground points in a narrow cone ahead, every radial speed
// beyond the ±3.995 m/s Doppler limit and wrapped by 2 v_max. The state is confident (vision), so
// the χ² gate rejects every point; the lock-out recovery must not fuse them either, although the
// wrapped speeds fit one (wrong) ego-velocity well. Without the aliasing guard (v_max unknown) it
// did, and the state's velocity jumped by metres per second (field1 / field2 blew up at 17.5 s /
// 5.7 s that way).
TEST(RadarFusion, AliasedScanAtElevenMetresPerSecondIsGatedAndNotRecovered) {
  FilterState x = movingState(true);
  x.nav.v_B = Vec3(11.2, 0.05, -0.2);
  x.radar.p_BS_B = Vec3(0.1, 0.0, -0.03);
  x.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel) = Mat3::Identity() * 0.05 * 0.05;
  const double v_max = 3.995;
  RadarScan scan;
  scan.t_ns = 17'500'000'000;
  for (int i = 0; i < 8; ++i) {
    const double az = (-10.0 + 20.0 * i / 7.0) * M_PI / 180.0;
    const double el = (-12.0 - 2.5 * (i % 4)) * M_PI / 180.0;
    const double range = 8.0 + i;
    RadarPoint p = consistentPoint(
        x, range * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)));
    ASSERT_GT(std::abs(p.v_r), v_max);
    p.v_r = std::fmod(p.v_r + v_max, 2.0 * v_max);  // SPEC §3's wrap into [−v_max, v_max)
    if (p.v_r < 0.0) p.v_r += 2.0 * v_max;
    p.v_r -= v_max;
    scan.points.push_back(p);
  }
  RadarFusionConfig config = RadarFusionConfig::preset("radvio");
  config.doppler.noise_variance = 0.02;  // the harness's
  config.doppler.max_unambiguous_speed_mps = v_max;
  // the wrapped scan agrees with itself: a well-conditioned ego-velocity, most points inliers
  const EgoVelocityEstimate ego = estimateEgoVelocity(scan, config.doppler.recovery_ego_velocity);
  ASSERT_EQ(ego.status, EgoVelocityStatus::kOk);
  EXPECT_GT(ego.inliers.size(), scan.points.size() / 2);
  EXPECT_GT((ego.v_R - x.nav.v_B).norm(), 5.0);  // and it is wrong

  FilterState guarded = x;
  const RadarScanReport rep = RadarFusion(config, x.radar).update(guarded, scan, Vec3::Zero());
  EXPECT_FALSE(rep.doppler.gate_recovered);
  EXPECT_EQ(rep.doppler.accepted, 0);
  EXPECT_EQ(rep.doppler.gated, 8);
  EXPECT_EQ(guarded.nav.v_B, x.nav.v_B);

  config.doppler.max_unambiguous_speed_mps = 0.0;  // the recovery as it was: no guard
  FilterState unguarded = x;
  const RadarScanReport bad = RadarFusion(config, x.radar).update(unguarded, scan, Vec3::Zero());
  EXPECT_TRUE(bad.doppler.gate_recovered);
  EXPECT_GT(bad.doppler.accepted, 4);
  EXPECT_GT((unguarded.nav.v_B - x.nav.v_B).norm(), 1.0);
}

// Below the Doppler limit nothing can be aliased and the recovery still rescues a wrong radar
// rotation; at a confident speed above it the plain gate decides, even for a clean scan.
TEST(RadarFusion, LockoutRecoveryRunsOnlyBelowTheDopplerLimit) {
  const FilterState truth = movingState(true);
  const FilterState x = rotatedConfidentState(truth);
  RadarFusionConfig config = RadarFusionConfig::preset("radvio");
  ASSERT_DOUBLE_EQ(config.doppler.max_unambiguous_speed_mps, 3.995);  // the IWR6843's
  FilterState slow = x;                                               // |v| = 2.0 m/s
  EXPECT_TRUE(RadarFusion(config, truth.radar)
                  .update(slow, denseScan(truth, 30), Vec3::Zero())
                  .doppler.gate_recovered);

  FilterState fast_truth = truth;
  fast_truth.nav.v_B *= 2.5;  // 5.1 m/s: the scan below is clean (not wrapped), yet the
  FilterState fast = x;       // state cannot rule out wrapped points, so no recovery
  fast.nav.v_B = fast_truth.nav.v_B;
  EXPECT_FALSE(RadarFusion(config, truth.radar)
                   .update(fast, denseScan(fast_truth, 30), Vec3::Zero())
                   .doppler.gate_recovered);
}

}  // namespace
}  // namespace rvio::estimator::radar

namespace rvio::estimator::radar {
namespace {

TEST(RadarFusion, FeatureDistanceByBearingMatchesThePixelQuery) {
  FilterState x(StateLayout(0, true));
  x.P = Eigen::MatrixXd::Identity(x.layout.dim(), x.layout.dim()) * 1e-4;
  x.nav.v_B = Vec3(1.0, 0.0, 0.0);
  Mat3 R_BC;
  R_BC << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  x.camera.q_BS = Quat(R_BC);
  RadarFusion fusion(RadarFusionConfig::preset("radvio"), x.radar);
  RadarScan scan;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      RadarPoint p;
      p.p_R = Vec3(6.0, -1.2 + 0.06 * i, -1.2 + 0.06 * j);
      p.v_r = -p.p_R.normalized().dot(x.nav.v_B);
      scan.points.push_back(p);
    }
  }
  fusion.update(x, scan, Vec3::Zero());
  const PinholeIntrinsics camera;
  const auto straight = fusion.featureDistance(x, Vec3::UnitZ(), camera);
  ASSERT_TRUE(straight.has_value());
  EXPECT_NEAR(*straight, 6.0, 0.25);
  const Vec3 up_left = Vec3(-0.1, -0.1, 1.0).normalized();
  const auto d = fusion.featureDistance(x, up_left, camera);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 6.0 / up_left.z(), 0.25);
  EXPECT_FALSE(fusion.featureDistance(x, -Vec3::UnitZ(), camera).has_value());  // behind
  RadarFusion off(RadarFusionConfig::preset("rio"), x.radar);
  EXPECT_FALSE(off.featureDistance(x, Vec3::UnitZ(), camera).has_value());
}

}  // namespace
}  // namespace rvio::estimator::radar
