// Tests for sensors/src/imu/imu_model.cpp, the IMU model without physics: Kalibr noise statistics
// (Allan deviation), sub-step averaging, ideal readings with noise off, seeded streams.
#include "rvio/sensors/imu/imu_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rvio::sensors {
namespace {

// Overlapping Allan variance of a rate signal y (sampled at dt) at cluster length m samples.
double allanVariance(const std::vector<double>& theta, double dt, size_t m) {
  // theta: cumulative integral of y, theta[0] = 0
  const size_t n = theta.size() - 1;
  const double tau = m * dt;
  double sum = 0;
  for (size_t k = 0; k + 2 * m <= n; ++k) {
    const double d = theta[k + 2 * m] - 2 * theta[k + m] + theta[k];
    sum += d * d;
  }
  return sum / (2 * tau * tau * static_cast<double>(n - 2 * m + 1));
}

struct AllanFit {
  double adev_1s;       // Allan deviation at τ = 1 s (noise density reading)
  double white, walk;   // fitted σ and σ_b of σ²(τ) = σ²/τ + σ_b² τ/3
};

AllanFit fitAllan(const std::vector<double>& y, double dt) {
  std::vector<double> theta(y.size() + 1, 0.0);
  for (size_t k = 0; k < y.size(); ++k) theta[k + 1] = theta[k] + y[k] * dt;
  AllanFit fit{};
  fit.adev_1s = std::sqrt(allanVariance(theta, dt, static_cast<size_t>(std::lround(1.0 / dt))));
  // relative least squares over log-spaced τ from 1 s to a tenth of the record, each point
  // weighted by its number of clusters (T/τ), the confidence of an Allan variance estimate
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  const double T = y.size() * dt;
  for (double tau = 1.0; tau <= T / 10; tau *= 1.25) {
    const size_t m = static_cast<size_t>(std::lround(tau / dt));
    const double t = m * dt, avar = allanVariance(theta, dt, m);
    const double w = std::sqrt(T / t);
    const Eigen::Vector2d row(w / t / avar, w * t / 3.0 / avar);
    A += row * row.transpose();
    b += w * row;  // target: avar / avar = 1
  }
  const Eigen::Vector2d x = A.ldlt().solve(b);
  fit.white = std::sqrt(std::max(0.0, x[0]));
  fit.walk = std::sqrt(std::max(0.0, x[1]));
  return fit;
}

// A static IMU of `hours` at `rate_hz`; returns the six rate signals (acc xyz, gyr xyz).
std::vector<std::vector<double>> staticRecord(const ImuParams& p, double hours, uint64_t seed) {
  ImuNoiseModel model(p, seed);
  const size_t n = static_cast<size_t>(hours * 3600.0 * p.rate_hz);
  std::vector<std::vector<double>> y(6, std::vector<double>(n));
  for (size_t k = 0; k < n; ++k) {
    const ImuSample s = model.apply(0, k, ImuReading{});
    for (int a = 0; a < 3; ++a) {
      y[a][k] = s.acc_B[a];
      y[3 + a][k] = s.gyr_B[a];
    }
  }
  return y;
}

void expectAllanRecovers(const ImuParams& p, const std::vector<std::vector<double>>& y,
                         bool check_walk) {
  for (int a = 0; a < 6; ++a) {
    const bool acc = a < 3;
    const double density = acc ? p.accelerometer_noise_density : p.gyroscope_noise_density;
    const double walk = acc ? p.accelerometer_random_walk : p.gyroscope_random_walk;
    const AllanFit fit = fitAllan(y[a], 1.0 / p.rate_hz);
    SCOPED_TRACE(std::string(acc ? "accelerometer " : "gyroscope ") + "xyz"[a % 3]);
    EXPECT_NEAR(fit.adev_1s / density, 1.0, 0.15);
    EXPECT_NEAR(fit.white / density, 1.0, 0.15);
    if (check_walk) {
      EXPECT_NEAR(fit.walk / walk, 1.0, 0.15);
    }
  }
}

TEST(ImuModel, AllanDeviationOfAnHourAt200HzRecoversNoiseDensitiesAtOneSecond) {
  const ImuParams p;  // VN100 defaults at 200 Hz
  expectAllanRecovers(p, staticRecord(p, 1.0, 20261215), false);
}

// The bias walk shows only beyond the crossover τ_c = √3 σ/σ_b (≈ 56 s for the gyro), so an hour
// holds ~60 independent walk intervals: ±9 % (1σ) on σ_b. A day at 10 Hz (the same number of
// samples as 1.2 h at 200 Hz; the densities do not depend on the rate) brings it to ±3 %.
TEST(ImuModel, AllanDeviationOfADayAt10HzRecoversNoiseDensitiesAndBiasWalks) {
  ImuParams p;
  p.rate_hz = 10.0;
  expectAllanRecovers(p, staticRecord(p, 24.0, 77), true);
}

TEST(ImuModel, WhiteNoiseHasDiscreteSigmaOverRootDt) {
  ImuParams p;
  p.accelerometer_random_walk = p.gyroscope_random_walk = 0;
  p.accelerometer_turn_on_bias = p.gyroscope_turn_on_bias = 0;
  p.rate_hz = 400;
  ImuNoiseModel model(p, 3);
  double s2 = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) s2 += model.apply(0, k, ImuReading{}).gyr_B.squaredNorm() / 3;
  EXPECT_NEAR(std::sqrt(s2 / n) / (p.gyroscope_noise_density * std::sqrt(p.rate_hz)), 1.0, 0.01);
}

TEST(ImuModel, NoiseOffGivesTheIdealReadingExactly) {
  ImuParams p;
  p.noise = false;
  ImuNoiseModel model(p, 99);
  ImuReading ideal;
  ideal.f_B = Eigen::Vector3d(0.1, -0.2, 9.81);
  ideal.omega_B = Eigen::Vector3d(0.3, 0.2, -0.1);
  for (uint64_t k = 0; k < 10; ++k) {
    const ImuSample s = model.apply(42, k, ideal);
    EXPECT_EQ(s.t_ns, 42);
    EXPECT_EQ(s.acc_B, ideal.f_B);
    EXPECT_EQ(s.gyr_B, ideal.omega_B);
  }
  EXPECT_EQ(model.accelerometerBias(), Eigen::Vector3d::Zero());
}

TEST(ImuModel, TurnOnBiasesFollowTheirSigmaAndDifferBySeed) {
  ImuParams p;
  double s2a = 0, s2g = 0;
  const int n = 4000;
  for (int seed = 0; seed < n; ++seed) {
    ImuNoiseModel m(p, seed);
    s2a += m.accelerometerBias().squaredNorm() / 3;
    s2g += m.gyroscopeBias().squaredNorm() / 3;
  }
  EXPECT_NEAR(std::sqrt(s2a / n) / p.accelerometer_turn_on_bias, 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(s2g / n) / p.gyroscope_turn_on_bias, 1.0, 0.05);
}

TEST(ImuModel, SameSeedSameBitsOtherSeedOrNameOtherNoise) {
  ImuParams p;
  ImuParams q = p;
  q.name = "imu1";
  ImuNoiseModel a(p, 5), b(p, 5), c(p, 6), d(q, 5);
  for (uint64_t k = 0; k < 100; ++k) {
    const ImuSample sa = a.apply(0, k, {}), sb = b.apply(0, k, {}), sc = c.apply(0, k, {}),
                    sd = d.apply(0, k, {});
    EXPECT_EQ(sa.acc_B, sb.acc_B);
    EXPECT_EQ(sa.gyr_B, sb.gyr_B);
    EXPECT_NE(sa.acc_B, sc.acc_B);
    EXPECT_NE(sa.gyr_B, sd.gyr_B);
  }
}

TEST(ImuModel, SamplesOutOfOrderAreRejected) {
  ImuNoiseModel m(ImuParams{}, 1);
  m.apply(0, 0, {});
  EXPECT_THROW(m.apply(0, 2, {}), std::logic_error);
}

TEST(ImuSubstepAverager, ForceOverHalfOpenStepsAndRateOverTheOtherHalf) {
  ImuSubstepAverager avg;
  // t = 0: the first period is instantaneous
  avg.add(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 10));
  ImuReading r = avg.take();
  EXPECT_EQ(r.f_B, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(r.omega_B, Eigen::Vector3d(0, 0, 10));
  // sub-steps t = 1..4 with f = t + 1 and ω_z = 10 (t + 1): force uses t = 0..3, rate t = 1..4
  for (int t = 1; t <= 4; ++t) avg.add(Eigen::Vector3d(t + 1, 0, 0), Eigen::Vector3d(0, 0, 10 * (t + 1)));
  r = avg.take();
  EXPECT_DOUBLE_EQ(r.f_B.x(), (1 + 2 + 3 + 4) / 4.0);
  EXPECT_DOUBLE_EQ(r.omega_B.z(), 10 * (2 + 3 + 4 + 5) / 4.0);
}

}  // namespace
}  // namespace rvio::sensors
