// Metrics against values worked out by hand on small fixtures (evo's definitions, see eval/*.h).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rvio/eval/ape.h"
#include "rvio/eval/association.h"
#include "rvio/eval/drift.h"
#include "rvio/eval/error_stats.h"
#include "rvio/eval/rpe.h"
#include "rvio/eval/run_metrics.h"

using namespace rvio;
using namespace rvio::eval;

namespace {

Eigen::Quaterniond yaw(double rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()));
}

StampedPose pose(double t_s, const Eigen::Vector3d& p, const Eigen::Quaterniond& q = yaw(0)) {
  StampedPose s;
  s.t_ns = secondsToNs(t_s);
  s.p_IB_I = p;
  s.q_IB = q;
  return s;
}

// Straight line along x: pose k at t = k s, x = k·step.
Trajectory line(int n, double step = 1.0) {
  Trajectory t;
  for (int k = 0; k < n; ++k) t.push_back(pose(k, Eigen::Vector3d(k * step, 0, 0)));
  return t;
}

std::vector<double> apeOf(const Trajectory& ref, const Trajectory& est) {
  return apeTranslationErrors(ref, alignOrigin(ref, est));
}

}  // namespace

TEST(Stats, HandComputed) {
  // errors 1, 2, 3, 4: mean 2.5, median 2.5, sse 30, rmse √7.5, population std √1.25
  const auto s = computeStats({4, 1, 3, 2});
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->mean, 2.5);
  EXPECT_DOUBLE_EQ(s->median, 2.5);
  EXPECT_DOUBLE_EQ(s->sse, 30.0);
  EXPECT_DOUBLE_EQ(s->rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s->std, std::sqrt(1.25));
  EXPECT_EQ(s->min, 1.0);
  EXPECT_EQ(s->max, 4.0);
  EXPECT_EQ(s->count, 4u);
  EXPECT_DOUBLE_EQ(computeStats({5, 1, 3})->median, 3.0);
  EXPECT_FALSE(computeStats({}));
}

TEST(Ape, IdentityIsZero) {
  const Trajectory t = line(41);
  for (double e : apeOf(t, t)) EXPECT_EQ(e, 0.0);
  const ConfigurationMetrics m = evaluateConfiguration("x", t, t);
  EXPECT_FALSE(m.failed) << m.failure_reason;
  EXPECT_EQ(*m.ape_m, 0.0);
  EXPECT_EQ(*m.rpe10_m, 0.0);
  EXPECT_EQ(*m.drift_cm_per_m, 0.0);
}

TEST(Ape, PureOffsetIsRemovedByOriginAlignment) {
  const Trajectory ref = line(30);
  Trajectory est = ref;
  for (auto& p : est) p.p_IB_I += Eigen::Vector3d(5, -2, 3);
  for (double e : apeOf(ref, est)) EXPECT_NEAR(e, 0.0, 1e-12);
  const ConfigurationMetrics m = evaluateConfiguration("x", ref, est);
  EXPECT_NEAR(*m.ape_m, 0.0, 1e-12);
  EXPECT_NEAR(*m.drift_cm_per_m, 0.0, 1e-12);
  // return-to-start ignores ground truth: ‖p_N − p_0‖ / L = 29 / 29 → 100 cm/m
  EXPECT_NEAR(*m.return_to_start_cm_per_m, 100.0, 1e-12);
}

TEST(Ape, WholeTrajectoryRotatedIsRemoved) {
  // the estimate is the reference seen in a frame yawed by 90° and shifted: T = Q0·P0⁻¹ undoes it
  const Trajectory ref = line(10);
  Trajectory est;
  const Eigen::Quaterniond r = yaw(M_PI / 2);
  for (const auto& p : ref)
    est.push_back(pose(nsToSeconds(p.t_ns), r * p.p_IB_I + Eigen::Vector3d(1, 1, 0), r * p.q_IB));
  for (double e : apeOf(ref, est)) EXPECT_NEAR(e, 0.0, 1e-12);
}

TEST(Ape, RotationAtTheStartGrowsLinearly) {
  // Positions right, but the initial heading wrong by 90°: aligning by the first pose turns the
  // whole estimate by −90° about p0 = 0, so pose k at (k,0,0) lands at (0,−k,0): eₖ = k·√2.
  // k = 0..4: RMSE = √2·√(30/5) = √12, mean = 2√2, median = 2√2, std = √2·√2 = 2, max = 4√2.
  Trajectory ref = line(5), est = line(5);
  for (auto& p : est) p.q_IB = yaw(M_PI / 2);
  const auto e = apeOf(ref, est);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(e[k], k * std::sqrt(2.0), 1e-12);
  const auto s = computeStats(e);
  EXPECT_NEAR(s->rmse, std::sqrt(12.0), 1e-12);
  EXPECT_NEAR(s->mean, 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s->median, 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s->std, 2.0, 1e-12);
  EXPECT_NEAR(s->max, 4 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s->sse, 60.0, 1e-10);
}

TEST(Rpe, HeadingErrorAtSegmentStartLeaksIntoTranslation) {
  // constant 90° heading error on a straight line: every 10 m segment is seen rotated, so the
  // relative translation error is ‖R(−90°)(10,0,0) − (10,0,0)‖ = 10√2 per pair
  Trajectory ref = line(41), est = line(41);
  for (auto& p : est) p.q_IB = yaw(M_PI / 2);
  const RpeResult r = rpeTranslation(ref, est, RpeOptions{});
  ASSERT_EQ(r.pairs.size(), 3u);  // boundaries at 10, 20, 30, 40
  for (double e : r.errors) EXPECT_NEAR(e, 10 * std::sqrt(2.0), 1e-12);
}

TEST(Drift, ConstantDrift) {
  // reference along x at 1 m per pose for 100 m; the estimate slides sideways 5 cm per metre:
  // eₖ = 0.05·k, APE RMSE = 0.05·√(mean k², k = 0..100) = 0.05·√3350,
  // final drift = 5 m / 100 m = 5 cm/m; RPE: every 10 m segment is 0.5 m off; all pairs from the
  // estimate (steps 1.00125 m): i = 0..90 (j = i + 10, 10.0125 m, 0.5 m off) and i = 91 (9.011 m
  // left, within ±1 m: 0.45 m off); i = 92 has 8.01 m left, outside.
  const Trajectory ref = line(101);
  Trajectory est = ref;
  for (size_t k = 0; k < est.size(); ++k) est[k].p_IB_I.y() = 0.05 * static_cast<double>(k);
  const ConfigurationMetrics m = evaluateConfiguration("x", ref, est);
  EXPECT_FALSE(m.failed) << m.failure_reason;
  EXPECT_NEAR(*m.ape_m, 0.05 * std::sqrt(3350.0), 1e-12);
  EXPECT_NEAR(*m.drift_cm_per_m, 5.0, 1e-12);
  EXPECT_NEAR(*m.rpe10_m, 0.5, 1e-12);
  EXPECT_EQ(m.rpe10->count, 9u);  // estimate steps 1.00125 m: boundaries at 10, 20, ..., 100
  EXPECT_NEAR(*m.rpe10_all_pairs_m, std::sqrt((91 * 0.25 + 0.45 * 0.45) / 92), 1e-12);
  EXPECT_EQ(m.rpe10_all_pairs->count, 92u);
}

TEST(Drift, ReturnToStartOnALoop) {
  // 10 m square flown back to the start (L = 40 m); the estimate ends 0.2 m from its start:
  // return-to-start = 0.2 / 40 × 100 = 0.5 cm/m
  Trajectory loop;
  const Eigen::Vector3d corners[] = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {0, 0, 0}};
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < 10; ++k) {
      loop.push_back(pose(c * 10 + k, corners[c] + (corners[c + 1] - corners[c]) * k / 10.0));
    }
  }
  loop.push_back(pose(40, corners[4]));
  EXPECT_NEAR(pathLength(loop), 40.0, 1e-12);
  Trajectory est = loop;
  est.back().p_IB_I = Eigen::Vector3d(0.2, 0, 0);
  EXPECT_NEAR(returnToStartCmPerM(est, pathLength(loop)), 0.5, 1e-12);
  EXPECT_NEAR(finalDriftCmPerM(loop, alignOrigin(loop, est), 40.0), 0.5, 1e-12);
}

// Reference 0..40 m along x at 1 m per pose; estimate with a 25 % scale error (1.25 m per pose).
class RpeScaleError : public ::testing::Test {
 protected:
  Trajectory ref = line(41, 1.0), est = line(41, 1.25);
};

TEST_F(RpeScaleError, ConsecutivePairsFromTheEstimate) {
  // estimate distance reaches 10 m every 8 poses: pairs (8,16) (16,24) (24,32) (32,40); the
  // reference covers 8 m of each, the estimate 10 m → 2.0 m per pair. The first 8 poses are not
  // covered.
  const RpeResult r = rpeTranslation(ref, est, RpeOptions{});
  const IndexPairs want = {{8, 16}, {16, 24}, {24, 32}, {32, 40}};
  EXPECT_EQ(r.pairs, want);
  for (double e : r.errors) EXPECT_DOUBLE_EQ(e, 2.0);
}

TEST_F(RpeScaleError, ConsecutivePairsFromTheReference) {
  RpeOptions o;
  o.distances_from = RpeDistancesFrom::kReference;
  const RpeResult r = rpeTranslation(ref, est, o);
  const IndexPairs want = {{10, 20}, {20, 30}, {30, 40}};
  EXPECT_EQ(r.pairs, want);
  for (double e : r.errors) EXPECT_DOUBLE_EQ(e, 2.5);
}

TEST_F(RpeScaleError, AllPairsFromTheReference) {
  // j = i + 10 for i = 0..30 (error 2.5); i = 31 reaches only 9 m, |9 − 10| = 1 ≤ tolerance 1 m,
  // kept with error 9·0.25 = 2.25; i ≥ 32 is more than 1 m short. RMSE = √((31·6.25 + 2.25²)/32).
  RpeOptions o;
  o.pairing = RpePairing::kAllPairs;
  o.distances_from = RpeDistancesFrom::kReference;
  const RpeResult r = rpeTranslation(ref, est, o);
  ASSERT_EQ(r.pairs.size(), 32u);
  EXPECT_EQ(r.pairs[0], std::make_pair(size_t{0}, size_t{10}));
  EXPECT_EQ(r.pairs[31], std::make_pair(size_t{31}, size_t{40}));
  EXPECT_DOUBLE_EQ(r.errors[0], 2.5);
  EXPECT_DOUBLE_EQ(r.errors[31], 2.25);
  EXPECT_NEAR(computeStats(r.errors)->rmse, std::sqrt(198.8125 / 32), 1e-12);
}

TEST_F(RpeScaleError, AllPairsFromTheEstimate) {
  // estimate distance 10 m = 8 poses: i = 0..32 (33 pairs), each 8 m of reference vs 10 m → 2.0;
  // 7 poses = 8.75 m is 1.25 m short, outside the ±1 m tolerance
  RpeOptions o;
  o.pairing = RpePairing::kAllPairs;
  const RpeResult r = rpeTranslation(ref, est, o);
  ASSERT_EQ(r.pairs.size(), 33u);
  for (size_t n = 0; n < r.pairs.size(); ++n) EXPECT_EQ(r.pairs[n].second, r.pairs[n].first + 8);
  for (double e : r.errors) EXPECT_DOUBLE_EQ(e, 2.0);
}

TEST_F(RpeScaleError, EvaluationTakesBothVariantsPairsFromTheEstimate) {
  // evo's default for -d 10 -u m with and without --all_pairs: the estimate's distances, so the
  // scored values are those of ConsecutivePairsFromTheEstimate and AllPairsFromTheEstimate
  // (2.0 m over 4 and 33 pairs), not the reference's (2.5 m; all pairs √(198.8125/32) m)
  const ConfigurationMetrics m = evaluateConfiguration("x", ref, est);
  EXPECT_DOUBLE_EQ(*m.rpe10_m, 2.0);
  EXPECT_EQ(m.rpe10->count, 4u);
  EXPECT_DOUBLE_EQ(*m.rpe10_all_pairs_m, 2.0);
  EXPECT_EQ(m.rpe10_all_pairs->count, 33u);
}

TEST(Rpe, AllPairsMatchesBruteForceArgmin) {
  // the binary search must pick what evo's argmin over every j > i picks, standing still included
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.0, 1.5);
  Trajectory t;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 300; ++k) {
    if (k % 17 != 0) p.x() += (k % 5 == 0) ? 0.0 : step(rng);  // some zero steps: plateaus
    t.push_back(pose(k, p));
  }
  RpeOptions o;
  o.pairing = RpePairing::kAllPairs;
  std::vector<double> d(t.size(), 0.0);
  for (size_t k = 1; k < t.size(); ++k) d[k] = d[k - 1] + (t[k].p_IB_I - t[k - 1].p_IB_I).norm();
  IndexPairs want;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    size_t best = i + 1;
    for (size_t j = i + 2; j < t.size(); ++j) {
      if (std::abs(d[j] - d[i] - 10.0) < std::abs(d[best] - d[i] - 10.0)) best = j;
    }
    if (std::abs(d[best] - d[i] - 10.0) <= 1.0) want.emplace_back(i, best);
  }
  EXPECT_GT(want.size(), 100u);
  EXPECT_EQ(pairsByPathDistance(t, o), want);
}

TEST(Rpe, TooShortHasNoPairs) {
  const Trajectory t = line(15);  // one boundary at 10 m: no consecutive pair
  EXPECT_TRUE(pairsByPathDistance(t, RpeOptions{}).empty());
  const ConfigurationMetrics m = evaluateConfiguration("x", t, t);
  EXPECT_FALSE(m.rpe10_m.has_value());
  EXPECT_FALSE(m.failed);
}

// Ground truth at 100 Hz: t = 0 s at the origin heading 0, t = 0.01 s at (1, 2, −4) yawed 90°.
Trajectory twoSampleGroundTruth() {
  return {pose(0.0, {0, 0, 0}, yaw(0)), pose(0.01, {1, 2, -4}, yaw(M_PI / 2))};
}

TEST(Association, BetweenSamplesPositionIsLinearAndAttitudeSlerped) {
  // t = 2.5 ms: s = 0.25, p = 0.25·(1, 2, −4) = (0.25, 0.5, −1); slerp of yaw 0 → 90° at 0.25 is
  // yaw 22.5°: q = (w, z) = (cos 11.25°, sin 11.25°) = (0.98078528040323, 0.19509032201613)
  const StampedPose p = groundTruthAt(twoSampleGroundTruth(), 2'500'000, 20'000'000);
  EXPECT_EQ(p.t_ns, 2'500'000);
  EXPECT_NEAR(p.p_IB_I.x(), 0.25, 1e-15);
  EXPECT_NEAR(p.p_IB_I.y(), 0.5, 1e-15);
  EXPECT_NEAR(p.p_IB_I.z(), -1.0, 1e-15);
  EXPECT_NEAR(p.q_IB.w(), 0.98078528040323, 1e-13);
  EXPECT_NEAR(p.q_IB.z(), 0.19509032201613, 1e-13);
  EXPECT_NEAR(p.q_IB.x(), 0.0, 1e-15);
  EXPECT_NEAR(p.q_IB.y(), 0.0, 1e-15);
  // the same rotation written with the opposite sign: slerp still takes the shorter arc
  Trajectory flipped = twoSampleGroundTruth();
  flipped[1].q_IB.coeffs() *= -1.0;
  const StampedPose f = groundTruthAt(flipped, 2'500'000, 20'000'000);
  EXPECT_NEAR(std::abs(f.q_IB.w()), 0.98078528040323, 1e-13);
  EXPECT_NEAR(std::abs(f.q_IB.z()), 0.19509032201613, 1e-13);
  EXPECT_GT(f.q_IB.w() * f.q_IB.z(), 0.0);  // yaw +22.5°, not the long way round
}

TEST(Association, ASampleStampTakesTheSampleUnchanged) {
  const Trajectory gt = twoSampleGroundTruth();
  for (const StampedPose& s : gt) {
    const StampedPose p = groundTruthAt(gt, s.t_ns, 0);  // no interval needed: no gap check
    EXPECT_EQ(p.p_IB_I, s.p_IB_I);
    EXPECT_EQ(p.q_IB.coeffs(), s.q_IB.coeffs());
  }
  const Association a = associate(gt, gt, AssociationOptions{0, 0});
  EXPECT_EQ(a.largest_gap_ns, 0);
  ASSERT_EQ(a.reference.size(), 2u);
  EXPECT_EQ(a.reference[1].p_IB_I, gt[1].p_IB_I);
}

// The message of the std::invalid_argument a call throws ("" if it does not throw).
template <typename F>
std::string invalidArgument(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Association, StampOutsideTheGroundTruthIsAnError) {
  const Trajectory gt = twoSampleGroundTruth();
  EXPECT_EQ(invalidArgument([&] { groundTruthAt(gt, 10'000'001, 20'000'000); }),
            "associate: estimate stamp t=0.010000 s is outside the ground truth "
            "[0.000000 s, 0.010000 s]");
  EXPECT_NE(invalidArgument([&] { groundTruthAt(gt, -1, 20'000'000); }).find("outside"),
            std::string::npos);
  // an estimate that runs on past the ground truth is refused, not scored on a shorter overlap
  const Trajectory est = {pose(0.005, {0, 0, 0}), pose(0.02, {0, 0, 0})};
  EXPECT_NE(invalidArgument([&] { associate(gt, est); }).find("t=0.020000 s is outside"),
            std::string::npos);
  EXPECT_NE(invalidArgument([&] { evaluateConfiguration("x", gt, est); }).find("outside"),
            std::string::npos);
  EXPECT_NE(invalidArgument([&] { groundTruthAt({}, 0, 20'000'000); }).find("no pose"),
            std::string::npos);
}

TEST(Association, StampInAGapLongerThanTheToleranceIsAnError) {
  // samples 40 ms apart: t = 30 ms is refused at the default 20 ms, interpolated at 50 ms
  const Trajectory gt = {pose(0.0, {0, 0, 0}), pose(0.04, {4, 0, 0})};
  EXPECT_EQ(invalidArgument([&] { groundTruthAt(gt, 30'000'000, 20'000'000); }),
            "associate: estimate stamp t=0.030000 s falls in a ground-truth gap from 0.000000 s "
            "to 0.040000 s, longer than the 0.020000 s allowed");
  EXPECT_NEAR(groundTruthAt(gt, 30'000'000, 50'000'000).p_IB_I.x(), 3.0, 1e-15);
}

TEST(Association, EveryEstimateStampWithTheOffsetApplied) {
  // ground truth at 100 Hz along x at 1 m per sample (100 m/s); estimate at 10 Hz stamped 3 ms
  // late: at t = k·0.1 + 0.003 the truth is x = 10k + 0.3
  Trajectory gt, est;
  for (int k = 0; k <= 100; ++k) gt.push_back(pose(k * 0.01, Eigen::Vector3d(k, 0, 0)));
  for (int k = 0; k < 10; ++k) est.push_back(pose(k * 0.1 + 0.003, Eigen::Vector3d(0, 0, 0)));
  const Association a = associate(gt, est);
  ASSERT_EQ(a.reference.size(), 10u);
  for (size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(a.reference[k].t_ns, est[k].t_ns);
    EXPECT_NEAR(a.reference[k].p_IB_I.x(), 10.0 * k + 0.3, 1e-9);
  }
  EXPECT_EQ(a.largest_gap_ns, 10'000'000);
  AssociationOptions undo;
  undo.estimate_offset_ns = -3'000'000;  // back on the samples: exact, no interpolation
  const Association b = associate(gt, est, undo);
  EXPECT_EQ(b.largest_gap_ns, 0);
  EXPECT_EQ(b.estimate[1].t_ns, 100'000'000);
  EXPECT_EQ(b.reference[1].p_IB_I.x(), 10.0);
}

TEST(Association, EstimateBetweenSamplesScoresAgainstTheTruthAtItsStamp) {
  // an estimate exactly on the true path but stamped off the 200 Hz grid (mid-chirp radar
  // updates, 2 ms past a sample): interpolated truth gives zero error, where the nearest sample
  // would give 10 m/s · 2 ms = 2 cm
  Trajectory gt, est;
  for (int k = 0; k <= 2000; ++k) gt.push_back(pose(k * 0.005, Eigen::Vector3d(0.05 * k, 0, 0)));
  for (int k = 0; k < 990; ++k) {
    const double t = k * 0.01 + 0.002;
    est.push_back(pose(t, Eigen::Vector3d(10.0 * t, 0, 0)));
  }
  const ConfigurationMetrics m = evaluateConfiguration("x", gt, est);
  EXPECT_FALSE(m.failed) << m.failure_reason;
  EXPECT_NEAR(*m.ape_m, 0.0, 1e-9);
  EXPECT_NEAR(*m.rpe10_m, 0.0, 1e-9);
}

TEST(Failure, EstimatorFlagNanDivergenceAndShortCoverage) {
  const Trajectory ref = line(101);
  EXPECT_EQ(evaluateConfiguration("x", ref, ref, {}, true).failure_reason,
            "the estimator reported itself diverged");

  Trajectory nan_est = ref;
  nan_est[50].p_IB_I.x() = std::nan("");
  const ConfigurationMetrics n = evaluateConfiguration("x", ref, nan_est);
  EXPECT_TRUE(n.failed);
  EXPECT_NE(n.failure_reason.find("non-finite pose"), std::string::npos) << n.failure_reason;
  EXPECT_NE(n.failure_reason.find("t=50.000 s"), std::string::npos) << n.failure_reason;
  EXPECT_FALSE(n.ape_m);

  // bound = max(10 m, 0.5·100 m) = 50 m: 49 m off half way is drift, 51 m off is divergence
  Trajectory off = ref;
  off[50].p_IB_I.y() = 49.0;
  EXPECT_FALSE(evaluateConfiguration("x", ref, off).failed);
  off[50].p_IB_I.y() = 51.0;
  const ConfigurationMetrics d = evaluateConfiguration("x", ref, off);
  EXPECT_TRUE(d.failed);
  EXPECT_NE(d.failure_reason.find("position error 51.0 m > bound 50.0 m"), std::string::npos)
      << d.failure_reason;
  EXPECT_TRUE(d.ape_m);  // kept for diagnosis

  // lost track: the end 15 cm/m of the 100 m path off, max(2 m, 15 m) = 15 m
  Trajectory lost = ref;
  lost.back().p_IB_I.y() = 14.9;
  EXPECT_FALSE(evaluateConfiguration("x", ref, lost).failed);
  lost.back().p_IB_I.y() = 15.1;
  const ConfigurationMetrics l = evaluateConfiguration("x", ref, lost);
  EXPECT_NE(l.failure_reason.find("lost: final position error 15.1 m > bound 15.0 m"),
            std::string::npos)
      << l.failure_reason;

  // 10 Hz at 10 m/s; a 30 m jump: over the 0.5 s window ‖(5, 0, 30)‖ / 0.5 s = 60.8 m/s > 50 m/s
  // while the error (30 m) is in bounds
  Trajectory ref10, fast;
  for (int k = 0; k <= 100; ++k) ref10.push_back(pose(0.1 * k, Eigen::Vector3d(k, 0, 0)));
  fast = ref10;
  for (size_t k = 60; k < fast.size(); ++k) fast[k].p_IB_I.z() = 30.0;
  const ConfigurationMetrics f = evaluateConfiguration("x", ref10, fast);
  EXPECT_NE(f.failure_reason.find("speed 60.8 m/s > bound 50.0 m/s at t=6.000 s"),
            std::string::npos)
      << f.failure_reason;
  // a filter update's 0.3 m step between 400 Hz outputs (120 m/s instantaneous) is no divergence
  Trajectory ref400, stepped;
  for (int k = 0; k <= 4000; ++k)
    ref400.push_back(pose(k / 400.0, Eigen::Vector3d(k / 40.0, 0, 0)));
  stepped = ref400;
  for (size_t k = 2000; k < stepped.size(); ++k) stepped[k].p_IB_I.y() = 0.3;
  EXPECT_FALSE(evaluateConfiguration("x", ref400, stepped).failed);

  const Trajectory early(ref.begin(), ref.begin() + 80);  // stops at 79 s of 100 s
  EXPECT_NE(evaluateConfiguration("x", ref, early).failure_reason.find("covers only"),
            std::string::npos);

  EXPECT_EQ(evaluateConfiguration("x", ref, {}).failure_reason, "no estimated pose");
  EXPECT_THROW(evaluateConfiguration("x", {}, ref), std::invalid_argument);
}
