// Tests for estimator/src/math/bearing.cpp: the S² identities of the bearing's ⊞/⊟ at step sizes
// from 0 to near π, its poles and tangent basis, and dμ/dδ against central differences.
#include "rvio/estimator/math/bearing.h"

#include <gtest/gtest.h>

#include <random>

#include "support/jacobian_check.h"

using namespace rvio::estimator;
using rvio::test::str;

namespace {

struct Step {
  const char* name;
  double magnitude;
};

const Step kSteps[] = {{"Zero", 0.0},
                       {"NanoRad", 1e-9},
                       {"TenMicroRad", 1e-5},
                       {"PointThreeRad", 0.3},
                       {"TwoRad", 2.0},
                       {"PiLessMilliRad", M_PI - 1e-3}};

class BearingStep : public ::testing::TestWithParam<Step> {};

}  // namespace

TEST_P(BearingStep, BoxPlusZeroAndBoxMinusInverse) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 30; ++k) {
    const Bearing mu = Bearing::fromVector(Vec3(n(rng), n(rng), n(rng)));
    EXPECT_LT((mu.boxPlus(Vec2::Zero()).vector() - mu.vector()).norm(), 1e-14);
    const Vec2 d = GetParam().magnitude * Vec2(n(rng), n(rng)).normalized();
    const Vec2 back = mu.boxPlus(d).boxMinus(mu);
    EXPECT_LT((back - d).norm(), 1e-7) << "mu " << str(mu.vector()) << " d " << str(d);
    EXPECT_NEAR(mu.boxPlus(d).vector().norm(), 1.0, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(NearZeroAndPi,
                         BearingStep,
                         ::testing::ValuesIn(kSteps),
                         [](const ::testing::TestParamInfo<Step>& info) {
                           return std::string(info.param.name);
                         });

TEST(Bearing, FromVectorHandlesPolesAndTangentBasisIsOrthonormal) {
  for (const Vec3& v : {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1e-12, 0, -1), Vec3(1, 2, 3)}) {
    const Bearing b = Bearing::fromVector(v);
    EXPECT_LT((b.vector() - v.normalized()).norm(), 1e-9) << str(v);
    const Mat32 n = b.tangentBasis();
    EXPECT_LT((n.transpose() * n - Eigen::Matrix2d::Identity()).norm(), 1e-12);
    EXPECT_LT((n.transpose() * b.vector()).norm(), 1e-12);
  }
}

TEST(Bearing, DerivativeMatchesNumeric) {
  const Bearing mu = Bearing::fromVector(Vec3(0.3, -0.2, 0.9));
  EXPECT_MANIFOLD_JACOBIAN_NEAR(
      "dμ/dδ",
      mu.derivative(),
      [](const Bearing& b) -> Vec3 { return b.vector(); },
      mu,
      [](const Bearing& b, const Eigen::VectorXd& d) { return b.boxPlus(Vec2(d)); },
      1e-8);
}
