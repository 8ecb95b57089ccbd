// SO(3) and S² manifold identities, near 0 and near π, and the Jacobians of the helpers.
#include <gtest/gtest.h>

#include <random>

#include "rvio/estimator/math/bearing.h"
#include "rvio/estimator/math/so3.h"
#include "support/numeric_diff.h"

using namespace rvio::estimator;
using rvio::test::numericJacobian;

namespace {

std::vector<Vec3> testRotations() {
  std::vector<Vec3> out;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (double angle : {0.0, 1e-9, 1e-6, 1e-3, 0.5, 2.0, M_PI - 1e-3, M_PI - 1e-7}) {
    for (int k = 0; k < 3; ++k) {
      Vec3 axis(n(rng), n(rng), n(rng));
      out.push_back(angle * axis.normalized());
    }
  }
  return out;
}

}  // namespace

TEST(So3, ExpLogRoundTripNearZeroAndPi) {
  for (const Vec3& theta : testRotations()) {
    const Vec3 back = logQuat(expQuat(theta));
    EXPECT_LT((back - theta).norm(), 1e-9 + 1e-9 * theta.norm()) << theta.transpose();
  }
}

TEST(So3, BoxPlusZeroAndBoxMinusInverse) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const Vec3& base : testRotations()) {
    const Quat q = expQuat(base);
    EXPECT_LT(logQuat((q * expQuat(Vec3::Zero())).conjugate() * q).norm(), 1e-12);
    for (const Vec3& d : testRotations()) {
      const Quat qd = q * expQuat(d);
      const Vec3 back = logQuat(q.conjugate() * qd);
      EXPECT_LT((back - d).norm(), 1e-8) << "base " << base.transpose() << " d " << d.transpose();
    }
  }
}

TEST(So3, RightJacobianMatchesNumeric) {
  for (const Vec3& theta : testRotations()) {
    if (theta.norm() > 3.0) continue;  // Jr⁻¹ of Log is singular at π; Jr itself is fine below
    const Mat3 jr = rightJacobian(theta);
    auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
      return logQuat(expQuat(theta).conjugate() * expQuat(theta + Vec3(d)));
    };
    const Eigen::MatrixXd num = numericJacobian(f, 3, 1e-6);
    EXPECT_LT((num - jr).cwiseAbs().maxCoeff(), 1e-6) << theta.transpose();
    EXPECT_LT((rightJacobianInverse(theta) * jr - Mat3::Identity()).norm(), 1e-8);
  }
}

TEST(So3, SkewIsCrossProduct) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

TEST(S2, BoxPlusZeroAndBoxMinusInverse) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 30; ++k) {
    const Bearing mu = Bearing::fromVector(Vec3(n(rng), n(rng), n(rng)));
    EXPECT_LT((mu.boxPlus(Vec2::Zero()).vector() - mu.vector()).norm(), 1e-14);
    for (double mag : {0.0, 1e-9, 1e-5, 0.3, 2.0, M_PI - 1e-3}) {
      const Vec2 d = mag * Vec2(n(rng), n(rng)).normalized();
      const Vec2 back = mu.boxPlus(d).boxMinus(mu);
      EXPECT_LT((back - d).norm(), 1e-7) << "mag " << mag;
      EXPECT_NEAR(mu.boxPlus(d).vector().norm(), 1.0, 1e-12);
    }
  }
}

TEST(S2, FromVectorHandlesPolesAndTangentBasisIsOrthonormal) {
  for (const Vec3& v : {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1e-12, 0, -1), Vec3(1, 2, 3)}) {
    const Bearing b = Bearing::fromVector(v);
    EXPECT_LT((b.vector() - v.normalized()).norm(), 1e-9) << v.transpose();
    const Mat32 n = b.tangentBasis();
    EXPECT_LT((n.transpose() * n - Eigen::Matrix2d::Identity()).norm(), 1e-12);
    EXPECT_LT((n.transpose() * b.vector()).norm(), 1e-12);
  }
}

TEST(S2, DerivativeMatchesNumeric) {
  const Bearing mu = Bearing::fromVector(Vec3(0.3, -0.2, 0.9));
  auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
    return mu.boxPlus(Vec2(d)).vector();
  };
  EXPECT_LT((numericJacobian(f, 2) - mu.derivative()).cwiseAbs().maxCoeff(), 1e-8);
}
