// Tests for estimator/src/camera/pinhole_camera.cpp: the projection's Jacobians against central
// differences, the unproject/project round trip.
#include "rvio/estimator/camera/pinhole_camera.h"

#include <gtest/gtest.h>

#include "support/jacobian_check.h"

using namespace rvio::estimator;
using rvio::test::str;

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
    EXPECT_JACOBIAN_NEAR(
        "projection at " + str(p), j, [&](const Vec3& q) { return *cam.project(q); }, p, 1e-5);
  }
}

TEST(PinholeCamera, BearingJacobianMatchesNumeric) {
  const PinholeCamera cam = testCamera();
  const Bearing mu = Bearing::fromVector(Vec3(0.2, 0.1, 1.0));
  Eigen::Matrix2d j;
  ASSERT_TRUE(cam.projectBearing(mu, &j));
  EXPECT_MANIFOLD_JACOBIAN_NEAR(
      "bearing projection",
      j,
      [&](const Bearing& b) { return *cam.projectBearing(b); },
      mu,
      [](const Bearing& b, const Eigen::VectorXd& d) { return b.boxPlus(Vec2(d)); },
      1e-4);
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
