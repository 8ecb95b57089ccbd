#include "rvio/core/random.h"

#include <gtest/gtest.h>

#include <cmath>

using rvio::RandomStream;

TEST(RandomStream, SameKeysSameValues) {
  RandomStream a(42, "imu0.accel"), b(42, "imu0.accel");
  for (uint64_t k = 0; k < 100; ++k) EXPECT_EQ(a.normal(k), b.normal(k));
}

TEST(RandomStream, StreamsAndSeedsAreIndependent) {
  RandomStream a(42, "imu0.accel"), b(42, "imu0.gyro"), c(43, "imu0.accel");
  int same_b = 0, same_c = 0;
  for (uint64_t k = 0; k < 1000; ++k) {
    same_b += a.uniform(k) == b.uniform(k);
    same_c += a.uniform(k) == c.uniform(k);
  }
  EXPECT_EQ(same_b, 0);
  EXPECT_EQ(same_c, 0);
}

TEST(RandomStream, NormalHasUnitMoments) {
  RandomStream r(7, "test");
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double x = r.normal(k);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(var, 1.0, 0.01);
}

TEST(RandomStream, UniformIsOpenInterval) {
  RandomStream r(1, "u");
  for (uint64_t k = 0; k < 100000; ++k) {
    const double u = r.uniform(k);
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}
