// NEES consistency of the filter on simulated-noise trajectories (seeded Monte Carlo): the IMU
// readings carry exactly the white noise and bias random walks the filter's ProcessNoise states,
// the initial error is drawn from the initial covariance, and body-velocity measurements (a
// linear update through the generic IEKF, as the radar/ego-velocity updates are) carry the noise
// the update assumes. Then the average NEES of the 15 navigation errors over the runs must be
// close to 15 (χ²₁₅): a covariance that is too small (overconfident) or too large fails.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <random>

#include "rvio/estimator/filter.h"
#include "support/synthetic_scene.h"

using namespace rvio::estimator;
using L = StateLayout;

namespace {

struct McOptions {
  int runs = 30;
  double seconds = 8.0;
  double velocity_noise_sigma = 0.05;  ///< m/s, what the measurements carry
  double velocity_noise_claimed = 0.05;  ///< m/s, what the update assumes
  double psd_scale = 1.0;                ///< filter's process noise × this (1: the truth)
  double velocity_rate_hz = 10.0;        ///< 0: IMU only
};

/// Average NEES over the runs at the checkpoints (2, 4, 6, 8 s).
std::vector<double> averageNees(const McOptions& o) {
  const rvio::test::WobbleTrajectory traj;
  FilterConfig cfg;
  cfg.max_features = 0;
  cfg.init.pos = 1e-4;
  cfg.init.vel = 1e-2;
  cfg.init.att = 1e-4;  // tilt ±0.6°: small enough for the linearisation to hold
  cfg.init.yaw = 1e-4;
  cfg.init.acc_bias = 1e-3;
  cfg.init.gyr_bias = 5e-7;
  const ProcessNoise truth_noise;  // vn100
  cfg.noise = truth_noise;
  cfg.noise.vel *= o.psd_scale;
  cfg.noise.att *= o.psd_scale;
  cfg.noise.acc_bias *= o.psd_scale;
  cfg.noise.gyr_bias *= o.psd_scale;
  cfg.noise.pos = 1e-12;  // the simulated position has no random walk of its own
  const double imu_dt = 0.005;
  const rvio::TimeNs imu_dt_ns = rvio::secondsToNs(imu_dt);
  const int checkpoints = 4;
  std::vector<double> nees(checkpoints, 0.0);
  std::mt19937 rng(2024);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto gauss3 = [&](double var) -> Vec3 {  // a Vec3, not a dangling Eigen expression
    const Vec3 u(n01(rng), n01(rng), n01(rng));
    return u * std::sqrt(var);
  };
  for (int run = 0; run < o.runs; ++run) {
    Filter filter(cfg);
    const rvio::test::TrajectoryPoint s0 = traj.at(0.0);
    filter.initialize(0, s0.q_IB.conjugate() * Vec3(0, 0, rvio::kGravity));
    FilterState& x = filter.state();
    // truth = estimate ⊞ δ, δ ~ N(0, P0)
    Vec3 b_a = gauss3(cfg.init.acc_bias), b_g = gauss3(cfg.init.gyr_bias);
    const Eigen::LLT<Mat3> att_llt(x.P.block<3, 3>(L::kAtt, L::kAtt));
    const Vec3 d_att = att_llt.matrixL() * Vec3(n01(rng), n01(rng), n01(rng));
    x.nav.q_IB = (s0.q_IB * expQuat(-d_att)).normalized();  // q_true = q_est ⊗ Exp(δθ)
    x.nav.p_IB_I = s0.p_IB_I - gauss3(cfg.init.pos);
    x.nav.v_B = s0.q_IB.conjugate() * s0.v_I - gauss3(cfg.init.vel);
    x.nav.acc_bias.setZero();  // the truth's biases are the draws b_a, b_g
    x.nav.gyr_bias.setZero();
    ImuBuffer imu;
    auto reading = [&](rvio::TimeNs t) {
      rvio::ImuSample m = traj.imu(t);
      m.acc_B += b_a + gauss3(truth_noise.vel / imu_dt);
      m.gyr_B += b_g + gauss3(truth_noise.att / imu_dt);
      b_a += gauss3(truth_noise.acc_bias * imu_dt);
      b_g += gauss3(truth_noise.gyr_bias * imu_dt);
      return m;
    };
    imu.push(reading(0));
    const rvio::TimeNs step = rvio::secondsToNs(0.05);
    const int vel_every = o.velocity_rate_hz > 0 ? static_cast<int>(20 / o.velocity_rate_hz) : 0;
    int k = 0, next_check = 0;
    for (rvio::TimeNs t = step; t <= rvio::secondsToNs(o.seconds); t += step, ++k) {
      while (imu.newest() < t) imu.push(reading(imu.newest() + imu_dt_ns));
      EXPECT_TRUE(filter.propagateTo(imu, t));
      const rvio::test::TrajectoryPoint s = traj.at(rvio::nsToSeconds(t));
      const Vec3 v_true_B = s.q_IB.conjugate() * s.v_I;
      if (vel_every > 0 && k % vel_every == 0) {
        const Vec3 z = v_true_B + Vec3(n01(rng), n01(rng), n01(rng)) * o.velocity_noise_sigma;
        const MatX R = MatX::Identity(3, 3) * o.velocity_noise_claimed * o.velocity_noise_claimed;
        IekfOptions opt;
        opt.max_iterations = 1;
        opt.chi2_threshold = 0.0;
        filter.update(R, [&](const FilterState& xi, VecX& r, MatX& H) {
          r = xi.nav.v_B - z;
          H = MatX::Zero(3, xi.layout.dim());
          H.block<3, 3>(0, L::kVel).setIdentity();
          return true;
        }, opt);
      }
      if (next_check < checkpoints && t == rvio::secondsToNs(2.0 * (next_check + 1))) {
        const FilterState& e = filter.state();
        Eigen::Matrix<double, 15, 1> d;
        d.segment<3>(L::kPos) = s.p_IB_I - e.nav.p_IB_I;
        d.segment<3>(L::kVel) = v_true_B - e.nav.v_B;
        d.segment<3>(L::kAtt) = logQuat(e.nav.q_IB.conjugate() * s.q_IB);
        d.segment<3>(L::kAccBias) = b_a - e.nav.acc_bias;
        d.segment<3>(L::kGyrBias) = b_g - e.nav.gyr_bias;
        const Eigen::Matrix<double, 15, 15> p = e.P.topLeftCorner<15, 15>();
        nees[next_check] += d.dot(p.ldlt().solve(d)) / o.runs;
        ++next_check;
      }
    }
  }
  return nees;
}

}  // namespace

// χ²₁₅ averaged over 30 runs has mean 15 and σ √(30/30) = 1; the bounds leave room for the
// filter's approximations (one F per interval, first-order bias coupling) but not for a
// covariance off by a factor of 2.
constexpr double kNeesLow = 15.0 * 0.6, kNeesHigh = 15.0 * 1.5;

TEST(FilterConsistency, ImuWithVelocityUpdatesHasConsistentCovariance) {
  const std::vector<double> nees = averageNees({});
  for (size_t i = 0; i < nees.size(); ++i) {
    std::printf("t %zu s: average NEES %.2f (15 expected)\n", 2 * (i + 1), nees[i]);
    EXPECT_GT(nees[i], kNeesLow) << "checkpoint " << i;
    EXPECT_LT(nees[i], kNeesHigh) << "checkpoint " << i;
  }
}

// The test can fail: a filter that claims 10× less measurement noise, or 20× less process noise,
// than the data carry is overconfident and leaves the bounds.
TEST(FilterConsistency, OverconfidentFiltersAreDetected) {
  McOptions claims_less_noise;
  claims_less_noise.velocity_noise_claimed = 0.005;
  claims_less_noise.runs = 10;
  EXPECT_GT(averageNees(claims_less_noise).back(), kNeesHigh);
  McOptions small_psd;
  small_psd.psd_scale = 0.05;
  small_psd.runs = 10;
  EXPECT_GT(averageNees(small_psd).back(), kNeesHigh);
}
