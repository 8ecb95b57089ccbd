// Pinhole projection: Jacobians against central differences, unproject/project round trip.
#include <gtest/gtest.h>

#include "rvio/estimator/camera/pinhole_camera.h"
#include "support/numeric_diff.h"

using namespace rvio::estimator;
using rvio::test::numericJacobian;

namespace {
PinholeCamera testCamera() {
  rvio::PinholeIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 400;
  k.fy = 410;
  k.cx = 319.5;
  k.cy = 239.5;
  return PinholeCamera(k);
}
}  // namespace

TEST(PinholeCamera, ProjectionJacobianMatchesNumeric) {
  const PinholeCamera cam = testCamera();
  for (const Vec3& p : {Vec3(0.3, -0.2, 2.0), Vec3(-1.0, 0.5, 1.5), Vec3(0, 0, 0.2)}) {
    Mat23 j;
    ASSERT_TRUE(cam.project(p, &j));
    auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
      return *cam.project(p + Vec3(d));
    };
    EXPECT_LT((numericJacobian(f, 3) - j).cwiseAbs().maxCoeff(), 1e-5) << p.transpose();
  }
}

TEST(PinholeCamera, BearingJacobianMatchesNumeric) {
  const PinholeCamera cam = testCamera();
  const Bearing mu = Bearing::fromVector(Vec3(0.2, 0.1, 1.0));
  Eigen::Matrix2d j;
  ASSERT_TRUE(cam.projectBearing(mu, &j));
  auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
    return *cam.projectBearing(mu.boxPlus(Vec2(d)));
  };
  EXPECT_LT((numericJacobian(f, 2) - j).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(PinholeCamera, UnprojectIsInverseAndBehindIsRejected) {
  const PinholeCamera cam = testCamera();
  for (const Vec2& px : {Vec2(0, 0), Vec2(319.5, 239.5), Vec2(639, 479), Vec2(100.25, 400.75)}) {
    EXPECT_LT((*cam.project(cam.unproject(px)) - px).norm(), 1e-9);
  }
  EXPECT_FALSE(cam.project(Vec3(0, 0, -1)));
  EXPECT_FALSE(cam.project(Vec3(1, 0, 0)));
  EXPECT_TRUE(cam.inImage(Vec2(10, 10), 8));
  EXPECT_FALSE(cam.inImage(Vec2(5, 10), 8));
  EXPECT_FALSE(cam.inImage(Vec2(635, 10), 8));
}
