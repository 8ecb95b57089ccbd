// Tests for sensors/src/radar/radar_model.cpp: the FMCW radar model against analytic worlds
// (issue 4's list).
#include "rvio/sensors/radar/radar_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radar_test_fixtures.h"
#include "rvio/sensors/radar/radar_geometry.h"

namespace rvio::sensors {
namespace {

using testing::bearingOf;
using testing::kDeg;
using testing::patchFacingOrigin;
using testing::quietParams;

AnalyticPlane wallAtX(double x, double reflectivity = 1.0) {
  AnalyticPlane p;
  p.point_I = {x, 0, 0};
  p.normal_I = Eigen::Vector3d(x > 0 ? -1.0 : 1.0, 0, 0);
  p.reflectivity = reflectivity;
  return p;
}

RadarScan scanOnce(const RadarParams& params,
                   const RayCaster& world,
                   const BodyMotion& motion = {},
                   const SensorExtrinsics& T_BR = {},
                   uint64_t seed = 1,
                   uint64_t index = 0) {
  return RadarModel(params, T_BR, seed).scan(0, index, motion, world);
}

TEST(RadarModel, WallPatchGivesExpectedRangeBinAndBearingCell) {
  const RadarParams params = quietParams();
  const double range = 8.0, az = 20 * kDeg;
  AnalyticRayCaster world;
  world.addPlane(patchFacingOrigin(range, az, 0.0, 0.25));
  const RadarScan scan = scanOnce(params, world);
  ASSERT_EQ(scan.points.size(), 1u);  // one patch, one range-Doppler cell, one target
  const RadarPoint& p = scan.points[0];
  const double bin = 2.0 / params.angle_fft_bins;
  EXPECT_NEAR(p.p_R.norm(),
              std::lround(range / params.range_resolution_m) * params.range_resolution_m,
              1e-12);
  EXPECT_NEAR(bearingOf(p).y(), std::lround(std::sin(az) / bin) * bin, 1e-12);
  EXPECT_NEAR(bearingOf(p).z(), 0.0, 1e-12);
  EXPECT_EQ(p.v_r, 0.0);

  // with the default noise the bearing stays within a cell of the truth at this SNR
  AnalyticRayCaster same;
  same.addPlane(patchFacingOrigin(range, az, 0.0, 0.25));
  const RadarScan noisy = scanOnce(RadarParams(), same);
  ASSERT_EQ(noisy.points.size(), 1u);
  EXPECT_NEAR(bearingOf(noisy.points[0]).y(), std::sin(az), 1.5 * bin);
}

// v_r of every point against the formula over the point's range bin: for a wall at distance D
// and a radar moving at speed s along its normal, v_r = −s cos θ = −s D / r.
void expectWallDoppler(double speed, double expected_boresight) {
  const RadarParams params = quietParams();
  const double D = 10.0, dr = params.range_resolution_m, dv = params.doppler_resolution_mps;
  AnalyticRayCaster world;
  world.addPlane(wallAtX(D));
  BodyMotion motion;
  motion.v_IB_I = {speed, 0, 0};
  RadarParams many = params;
  many.max_points = 100000;
  many.peak_grouping = false;  // every range ring of the wall
  const RadarScan scan = scanOnce(many, world, motion);
  ASSERT_GT(scan.points.size(), 10u);
  bool saw_boresight = false;
  for (const RadarPoint& p : scan.points) {
    const double r = p.p_R.norm();
    // the truth lies in the range bin [r − Δr/2, r + Δr/2]
    const double v_lo = -speed * D / (r - dr / 2), v_hi = -speed * D / (r + dr / 2);
    const double mid = wrapDoppler(0.5 * (v_lo + v_hi), params.v_max_mps);
    const double err = std::abs(wrapDoppler(p.v_r - mid, params.v_max_mps));
    EXPECT_LE(err, 0.5 * std::abs(v_hi - v_lo) + 0.5 * dv + 1e-9) << "range " << r;
    EXPECT_LE(std::abs(p.v_r), params.v_max_mps + 1e-12);
    EXPECT_NEAR(std::remainder(p.v_r, dv), 0.0, 1e-9);  // on the Doppler grid
    if (r < D + dr) {                                   // the cell straight ahead
      saw_boresight = true;
      EXPECT_NEAR(p.v_r, expected_boresight, 0.5 * dv + 0.01);
    }
  }
  EXPECT_TRUE(saw_boresight);
}

TEST(RadarModel, TranslationTowardWallAt2mpsGivesMinus2) { expectWallDoppler(2.0, -2.0); }

TEST(RadarModel, TranslationTowardWallAt5mpsWrapsTo2p99) {
  EXPECT_NEAR(wrapDoppler(-5.0, 3.995), -5.0 + 7.99, 1e-12);
  expectWallDoppler(5.0, -5.0 + 7.99);
}

TEST(RadarModel, RotationOnlyGivesLeverArmRadialSpeeds) {
  RadarParams params = quietParams();
  params.max_points = 100000;
  params.peak_grouping = false;  // every Doppler band
  SensorExtrinsics T_BR;
  T_BR.q_BS = Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(-10 * kDeg, Eigen::Vector3d::UnitY());
  T_BR.p_BS_B = {0.3, -0.2, 0.1};
  BodyMotion motion;
  motion.q_IB = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  motion.p_IB_I = {1, 2, 3};
  motion.w_IB_B = {1.2, -1.8, 4.5};
  // the radar sits inside a sphere: every ray hits at normal incidence
  AnalyticRayCaster world;
  AnalyticSphere sphere;
  sphere.center_I = motion.p_IB_I + motion.q_IB * T_BR.p_BS_B;
  sphere.radius = 6.0;
  world.addSphere(sphere);
  const RadarScan scan = scanOnce(params, world, motion, T_BR);
  ASSERT_GT(scan.points.size(), 10u);

  // independent truth: the radar origin's world velocity ω_I × (R_IB p_BR_B)
  const Eigen::Vector3d w_I = motion.q_IB * motion.w_IB_B;
  const Eigen::Vector3d v_origin_I = w_I.cross(motion.q_IB * T_BR.p_BS_B);
  const Eigen::Quaterniond q_IR = motion.q_IB * T_BR.q_BS;
  const double speed = v_origin_I.norm();
  ASSERT_GT(speed, 5 * params.doppler_resolution_mps);
  double max_truth = 0.0;
  for (const RadarPoint& p : scan.points) {
    const double truth = -(q_IR * bearingOf(p)).dot(v_origin_I);
    max_truth = std::max(max_truth, std::abs(truth));
    // Doppler bin (Δv/2), bearing grid snap and merging (≤ 0.05 in the unit bearing)
    EXPECT_NEAR(p.v_r, truth, 0.5 * params.doppler_resolution_mps + 0.05 * speed);
  }
  EXPECT_GT(max_truth, 0.5 * speed);  // the scan does see large radial speeds
}

// A sphere around the radar well inside, just inside, just beyond and well beyond its 20.013 m
// range.
class RadarModelInASphere : public ::testing::TestWithParam<double> {};

TEST_P(RadarModelInASphere, NothingOutsideFieldOfViewOrBeyondMaxRange) {
  const double radius = GetParam();
  RadarParams params;  // default noise: bearings near the FoV edge get pushed across it
  params.max_points = 100000;
  params.peak_grouping = false;
  params.false_alarms_per_scan = 20.0;
  params.snr_at_1m_db = 70.0;  // strong returns up to the FoV edge and the maximum range
  const RadarModel model(params, {}, 3);
  const double half_az = 0.5 * params.fov_az_deg * kDeg, half_el = 0.5 * params.fov_el_deg * kDeg;
  AnalyticRayCaster world;
  AnalyticSphere sphere;
  sphere.radius = radius;
  world.addSphere(sphere);
  double widest_az = 0.0;
  size_t total = 0;
  for (uint64_t k = 0; k < 5; ++k) {
    const RadarScan scan = model.scan(0, k, {}, world);
    total += scan.points.size();
    for (const RadarPoint& p : scan.points) {
      const Eigen::Vector3d mu = bearingOf(p);
      EXPECT_LE(p.p_R.norm(), params.max_range_m);
      EXPECT_LE(std::abs(azimuth(mu)), half_az + 1e-9);
      EXPECT_LE(std::abs(elevation(mu)), half_el + 1e-9);
      if (p.p_R.norm() > radius - 0.1 && p.p_R.norm() < radius + 0.1) {
        widest_az = std::max(widest_az, std::abs(azimuth(mu)));
      }
    }
  }
  EXPECT_GT(total, 0u);
  if (radius < params.max_range_m) {
    EXPECT_GT(widest_az, half_az - 10 * kDeg) << "the FoV edge is populated";
  } else {
    EXPECT_EQ(widest_az, 0.0) << "no true return beyond max range";
  }
}

INSTANTIATE_TEST_SUITE_P(Radii,
                         RadarModelInASphere,
                         ::testing::Values(12.0, 19.95, 20.05, 30.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "Radius" + std::to_string(std::lround(info.param * 100.0)) + "cm";
                         });

TEST(RadarModel, HalvingReflectivityLowersSnrBy3dB) {
  const RadarParams params = quietParams();
  AnalyticRayCaster strong, weak;
  strong.addPlane(patchFacingOrigin(6.0, 5 * kDeg, -3 * kDeg, 0.4, 0.8));
  weak.addPlane(patchFacingOrigin(6.0, 5 * kDeg, -3 * kDeg, 0.4, 0.4));
  const RadarScan a = scanOnce(params, strong), b = scanOnce(params, weak);
  ASSERT_EQ(a.points.size(), 1u);
  ASSERT_EQ(b.points.size(), 1u);
  EXPECT_NEAR(a.points[0].snr_db - b.points[0].snr_db, 10 * std::log10(2.0), 1e-9);
  EXPECT_EQ(a.points[0].p_R, b.points[0].p_R);
}

AnalyticRayCaster clutterScene(double reflectivity) {
  AnalyticRayCaster world;
  AnalyticPlane ground;
  ground.point_I = {0, 0, -2.5};
  ground.reflectivity = reflectivity;
  world.addPlane(ground);
  for (int k = 0; k < 12; ++k) {
    AnalyticSphere s;
    s.center_I = {4.0 + 1.3 * k, 5.0 * std::sin(1.7 * k), 0.5 * std::cos(2.3 * k)};
    s.radius = 0.3;
    s.reflectivity = 5.0 * reflectivity;
    world.addSphere(s);
  }
  return world;
}

TEST(RadarModel, LowReflectivitySceneGivesFewerPoints) {
  RadarParams params;
  params.max_points = 100000;
  const RadarModel model(params, {}, 11);
  const AnalyticRayCaster bright = clutterScene(0.2), dark = clutterScene(0.00002);
  size_t n_bright = 0, n_dark = 0;
  BodyMotion motion;
  motion.v_IB_I = {1.0, 0.3, 0.0};
  for (uint64_t k = 0; k < 10; ++k) {
    n_bright += model.scan(0, k, motion, bright).points.size();
    n_dark += model.scan(0, k, motion, dark).points.size();
  }
  EXPECT_GT(n_bright, 5 * n_dark) << n_bright << " vs " << n_dark;
  EXPECT_GT(n_bright, 0u);
}

bool sameBits(const RadarScan& a, const RadarScan& b) {
  if (a.t_ns != b.t_ns || a.chirp_duration_ns != b.chirp_duration_ns) return false;
  if (a.points.size() != b.points.size()) return false;
  for (size_t k = 0; k < a.points.size(); ++k) {
    if (a.points[k].p_R != b.points[k].p_R || a.points[k].v_r != b.points[k].v_r ||
        a.points[k].snr_db != b.points[k].snr_db) {
      return false;
    }
  }
  return true;
}

TEST(RadarModel, DeterministicForASeed) {
  RadarParams params;
  params.false_alarms_per_scan = 3.0;
  params.multipath_ghosts = true;
  const AnalyticRayCaster world = clutterScene(0.3);
  BodyMotion motion;
  motion.v_IB_I = {2.0, -1.0, 0.2};
  motion.w_IB_B = {0.1, 0.2, 0.5};
  const RadarScan a = RadarModel(params, {}, 7).scan(100, 4, motion, world);
  const RadarScan b = RadarModel(params, {}, 7).scan(100, 4, motion, world);
  const RadarScan c = RadarModel(params, {}, 8).scan(100, 4, motion, world);
  const RadarScan d = RadarModel(params, {}, 7).scan(100, 5, motion, world);
  ASSERT_GT(a.points.size(), 3u);
  EXPECT_TRUE(sameBits(a, b));
  EXPECT_FALSE(sameBits(a, c));
  EXPECT_FALSE(sameBits(a, d));
}

TEST(RadarModel, ReturnsWithinResolutionMergeWithSnrWeightedBearing) {
  const RadarParams params = quietParams();
  const double bin = 2.0 / params.angle_fft_bins;
  // same range and Doppler, 10° apart: one point between them, nearer the stronger one
  AnalyticRayCaster close;
  close.addPlane(patchFacingOrigin(7.0, 0.0, 0.0, 0.2, 1.0));
  close.addPlane(patchFacingOrigin(7.0, 10 * kDeg, 0.0, 0.2, 3.0));
  const RadarScan merged = scanOnce(params, close);
  ASSERT_EQ(merged.points.size(), 1u);
  EXPECT_NEAR(bearingOf(merged.points[0]).y(), 0.75 * std::sin(10 * kDeg), 0.5 * bin + 0.01);
  // 40° apart: resolved into two points
  AnalyticRayCaster apart;
  apart.addPlane(patchFacingOrigin(7.0, -20 * kDeg, 0.0, 0.2));
  apart.addPlane(patchFacingOrigin(7.0, 20 * kDeg, 0.0, 0.2));
  EXPECT_EQ(scanOnce(params, apart).points.size(), 2u);
}

TEST(RadarModel, PeakGroupingKeepsLocalMaximaOnly) {
  RadarParams params = quietParams();
  params.max_points = 100000;
  AnalyticRayCaster world;
  world.addPlane(wallAtX(6.0));
  RadarScanStats with_stats, without_stats;
  const RadarScan grouped = RadarModel(params, {}, 1).scan(0, 0, {}, world, &with_stats);
  params.peak_grouping = false;
  const RadarScan all = RadarModel(params, {}, 1).scan(0, 0, {}, world, &without_stats);
  EXPECT_EQ(with_stats.targets, without_stats.targets);
  EXPECT_LT(with_stats.peaks, without_stats.peaks / 3);
  EXPECT_LT(grouped.points.size(), all.points.size() / 3);
  // the strongest return of the wall (straight ahead, nearest) is a peak and survives
  ASSERT_FALSE(grouped.points.empty());
  EXPECT_EQ(grouped.points[0].snr_db, all.points[0].snr_db);
  EXPECT_EQ(grouped.points[0].p_R, all.points[0].p_R);
  // two patches at ranges one bin apart in the same direction: only the stronger stays
  AnalyticRayCaster pair;
  pair.addPlane(patchFacingOrigin(5.0, 0.0, 0.0, 0.3, 1.0));
  pair.addPlane(patchFacingOrigin(5.0 + params.range_resolution_m, 0.4 * kDeg, 0.0, 0.6, 0.2));
  params.peak_grouping = true;
  const RadarScan two = RadarModel(params, {}, 1).scan(0, 0, {}, pair);
  ASSERT_EQ(two.points.size(), 1u);
  EXPECT_NEAR(two.points[0].p_R.norm(), std::lround(5.0 / params.range_resolution_m) * params.range_resolution_m, 1e-9);
}

TEST(RadarModel, CapKeepsTheStrongestPoints) {
  RadarParams params;
  params.max_points = 100000;
  const AnalyticRayCaster world = clutterScene(0.5);
  const RadarScan all = scanOnce(params, world);
  ASSERT_GT(all.points.size(), 5u);
  params.max_points = 5;
  RadarScanStats stats;
  const RadarScan capped = RadarModel(params, {}, 1).scan(0, 0, {}, world, &stats);
  ASSERT_EQ(capped.points.size(), 5u);
  EXPECT_EQ(stats.dropped_by_cap, static_cast<int>(all.points.size()) - 5);
  for (size_t k = 0; k < 5; ++k) EXPECT_EQ(capped.points[k].snr_db, all.points[k].snr_db);
}

TEST(RadarModel, FalseAlarmsHaveTheConfiguredRateAndStayInside) {
  RadarParams params;
  params.false_alarms_per_scan = 4.0;
  const RadarModel model(params, {}, 5);
  const AnalyticRayCaster empty;
  const int scans = 400;
  size_t total = 0;
  for (int k = 0; k < scans; ++k) {
    for (const RadarPoint& p : model.scan(0, k, {}, empty).points) {
      ++total;
      EXPECT_LE(p.p_R.norm(), params.max_range_m);
      EXPECT_GE(p.p_R.norm(), params.min_range_m);
      EXPECT_TRUE(model.inFieldOfView(bearingOf(p)));
      EXPECT_GE(p.snr_db, params.snr_threshold_db);
    }
  }
  EXPECT_NEAR(double(total) / scans, 4.0, 0.4);  // Poisson: σ of the mean = 0.1
}

TEST(RadarModel, MultipathGhostAppearsAtThePathLength) {
  RadarParams params = quietParams();
  params.max_points = 100000;
  params.peak_grouping = false;  // the ghost's rings are as strong as each other
  AnalyticRayCaster world;
  world.addPlane(wallAtX(5.0));
  world.addPlane(wallAtX(-3.0));  // behind the radar: only a bounce reaches it
  auto near13 = [&](const RadarScan& s) {
    int n = 0;
    for (const RadarPoint& p : s.points) n += std::abs(p.p_R.norm() - 13.0) < 0.1;
    return n;
  };
  EXPECT_EQ(near13(scanOnce(params, world)), 0);
  params.multipath_ghosts = true;
  EXPECT_GT(near13(scanOnce(params, world)), 0);
}

// A side wall and a far wall, the radar moving sideways: a mirror ghost's radial speed matches the
// bearing it is reported at (−μᵀ v), a triangle path's does not: it averages the two ends' rates,
// −(μ_A + μ_B)ᵀ v / 2, and is reported along μ_A or μ_B.
TEST(RadarModel, TriangleMultipathIsDopplerInconsistentMirrorGhostsAreNot) {
  RadarParams params = quietParams();
  params.max_points = 100000;
  params.peak_grouping = false;
  params.multipath_ghosts = true;
  params.ghost_loss_db = 0.0;  // strong enough to be detected in this small world
  params.snr_at_1m_db = 70.0;
  AnalyticRayCaster world;
  AnalyticPlane side;
  side.point_I = {0, 2, 0};
  side.normal_I = {0, -1, 0};
  world.addPlane(side);
  world.addPlane(wallAtX(8.0));
  BodyMotion motion;
  motion.v_IB_I = {0.0, 2.0, 0.0};
  auto inconsistent = [&](const RadarScan& s) {
    int n = 0;
    for (const RadarPoint& p : s.points) {
      n += std::abs(p.v_r - radialSpeed(bearingOf(p), motion.v_IB_I)) > 0.3;
    }
    return n;
  };
  const RadarScan mirror = scanOnce(params, world, motion);
  EXPECT_EQ(inconsistent(mirror), 0);
  params.multipath_triangles = true;
  const RadarScan triangles = scanOnce(params, world, motion);
  EXPECT_GT(triangles.points.size(), mirror.points.size());
  EXPECT_GT(inconsistent(triangles), 0);
}

TEST(RadarModel, StampedAtFrameStartWithChirpDuration) {
  const AnalyticRayCaster world = clutterScene(0.5);
  const RadarScan scan = RadarModel(RadarParams(), {}, 1).scan(123456789, 0, {}, world);
  EXPECT_EQ(scan.t_ns, 123456789);
  EXPECT_EQ(scan.chirp_duration_ns, 18400000);
  EXPECT_EQ(scan.midChirpNs(), 123456789 + 9200000);
}

TEST(RadarModel, RayGridCoversTheFieldOfViewFinerThanTheAngleGrid) {
  const RadarParams params;
  const RadarModel model(params, {}, 1);
  double widest = 0.0;
  for (const auto& mu : model.rayDirections_R()) {
    EXPECT_NEAR(mu.norm(), 1.0, 1e-12);
    EXPECT_TRUE(model.inFieldOfView(mu));
    widest = std::max(widest, std::abs(azimuth(mu)));
  }
  EXPECT_GT(widest, 0.5 * params.fov_az_deg * kDeg - 3 * kDeg);
  // rays_per_bin² rays per angle bin: the count scales with it
  RadarParams coarse = params;
  coarse.rays_per_bin = 1;
  const double ratio =
      double(model.rayDirections_R().size()) / RadarModel(coarse, {}, 1).rayDirections_R().size();
  EXPECT_NEAR(ratio, 4.0, 0.2);
}

TEST(RadarModel, BadParametersAreRejected) {
  RadarParams p;
  p.v_max_mps = 0.0;
  EXPECT_THROW(RadarModel(p, {}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rvio::sensors
