// Tests for estimator/src/math/so3.cpp: the SO(3) identities at rotation angles from 0 to near π,
// and the right Jacobian against central differences.
#include "rvio/estimator/math/so3.h"

#include <gtest/gtest.h>

#include <random>

#include "support/jacobian_check.h"

using namespace rvio::estimator;
using rvio::test::str;

namespace {

struct Angle {
  const char* name;
  double rad;
};

const Angle kAngles[] = {{"Zero", 0.0},
                         {"NanoRad", 1e-9},
                         {"MicroRad", 1e-6},
                         {"MilliRad", 1e-3},
                         {"HalfRad", 0.5},
                         {"TwoRad", 2.0},
                         {"PiLessMilliRad", M_PI - 1e-3},
                         {"PiLess1e7Rad", M_PI - 1e-7}};
constexpr int kNumAngles = sizeof(kAngles) / sizeof(kAngles[0]);
constexpr int kAxesPerAngle = 3;

// kAxesPerAngle rotations of each angle about random axes (seeded), angle by angle.
const std::vector<Vec3>& testRotations() {
  static const std::vector<Vec3> out = [] {
    std::vector<Vec3> v;
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    for (const Angle& angle : kAngles) {
      for (int k = 0; k < kAxesPerAngle; ++k) {
        Vec3 axis(n(rng), n(rng), n(rng));
        v.push_back(angle.rad * axis.normalized());
      }
    }
    return v;
  }();
  return out;
}

// The rotations of one angle of kAngles, the parameter being its index.
class So3AtAngle : public ::testing::TestWithParam<int> {
 protected:
  std::vector<Vec3> rotations() const {
    const auto first = testRotations().begin() + GetParam() * kAxesPerAngle;
    return {first, first + kAxesPerAngle};
  }
};

std::string angleName(const ::testing::TestParamInfo<int>& info) {
  return kAngles[info.param].name;
}

}  // namespace

TEST_P(So3AtAngle, ExpLogRoundTrip) {
  for (const Vec3& theta : rotations()) {
    const Vec3 back = logQuat(expQuat(theta));
    EXPECT_LT((back - theta).norm(), 1e-9 + 1e-9 * theta.norm()) << str(theta);
  }
}

TEST_P(So3AtAngle, BoxPlusZeroAndBoxMinusInverse) {
  for (const Vec3& base : rotations()) {
    const Quat q = expQuat(base);
    EXPECT_LT(logQuat((q * expQuat(Vec3::Zero())).conjugate() * q).norm(), 1e-12);
    for (const Vec3& d : testRotations()) {
      const Quat qd = q * expQuat(d);
      const Vec3 back = logQuat(q.conjugate() * qd);
      EXPECT_LT((back - d).norm(), 1e-8) << "base " << str(base) << " d " << str(d);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(NearZeroAndPi, So3AtAngle, ::testing::Range(0, kNumAngles), angleName);

// Jr⁻¹ of Log is singular at π; Jr itself is checked up to 2 rad (all but the last two angles).
class So3RightJacobian : public So3AtAngle {};

TEST_P(So3RightJacobian, MatchesNumeric) {
  for (const Vec3& theta : rotations()) {
    const Mat3 jr = rightJacobian(theta);
    const Quat q = expQuat(theta);
    EXPECT_JACOBIAN_NEAR(
        "Jr at " + str(theta),
        jr,
        [&](const Vec3& t) -> Vec3 { return logQuat(q.conjugate() * expQuat(t)); },
        theta,
        1e-6);
    EXPECT_LT((rightJacobianInverse(theta) * jr - Mat3::Identity()).norm(), 1e-8) << str(theta);
  }
}

INSTANTIATE_TEST_SUITE_P(UpToTwoRad,
                         So3RightJacobian,
                         ::testing::Range(0, kNumAngles - 2),
                         angleName);

TEST(So3, SkewIsCrossProduct) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}
