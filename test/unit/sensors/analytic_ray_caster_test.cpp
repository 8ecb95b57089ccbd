// The analytic ray caster that the sensor tests stand on.
#include "rvio/sensors/analytic_ray_caster.h"

#include <gtest/gtest.h>

namespace rvio::sensors {
namespace {

TEST(AnalyticRayCaster, SphereHitDistanceNormalAndVelocity) {
  AnalyticRayCaster world;
  AnalyticSphere s;
  s.center_I = {5, 0, 0};
  s.radius = 1.0;
  s.reflectivity = 0.7;
  s.motion.v_I = {-2, 0, 0};
  s.motion.w_I = {0, 0, 1};
  const int id = world.addSphere(s);
  const RayHit h = world.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 100.0);
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(h.target_id, id);
  EXPECT_NEAR(h.distance, 4.0, 1e-12);
  EXPECT_LT((h.normal_I - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
  EXPECT_EQ(h.reflectivity, 0.7);
  // v + ω × (p − c) = (−2, 0, 0) + (0, 0, 1) × (−1, 0, 0) = (−2, −1, 0)
  EXPECT_LT((h.velocity_I - Eigen::Vector3d(-2, -1, 0)).norm(), 1e-12);
  EXPECT_FALSE(world.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 3.9).hit());
  EXPECT_FALSE(world.cast(Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX(), 100).hit());
}

TEST(AnalyticRayCaster, NearestOfPlaneAndRectangle) {
  AnalyticRayCaster world;
  AnalyticPlane wall;
  wall.point_I = {10, 0, 0};
  wall.normal_I = {1, 0, 0};  // facing away: the normal is flipped toward the ray
  world.addPlane(wall);
  AnalyticPlane patch;
  patch.point_I = {4, 0, 0};
  patch.normal_I = {-1, 0, 0};
  patch.axis_u_I = {0, 1, 0};
  patch.half_u = 0.5;
  patch.half_v = 0.5;
  world.addPlane(patch);
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  RayHit h = world.cast(o, Eigen::Vector3d::UnitX(), 100);
  EXPECT_EQ(h.target_id, 1);
  EXPECT_NEAR(h.distance, 4.0, 1e-12);
  h = world.cast(o, Eigen::Vector3d(4, 1, 0).normalized(), 100);  // passes beside the patch
  EXPECT_EQ(h.target_id, 0);
  EXPECT_LT((h.normal_I - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
  EXPECT_NEAR(h.point_I.x(), 10.0, 1e-12);
}

TEST(AnalyticRayCaster, FanEqualsSingleCasts) {
  AnalyticRayCaster world;
  AnalyticSphere s;
  s.center_I = {3, 1, 0};
  world.addSphere(s);
  std::vector<Eigen::Vector3d> dirs = {Eigen::Vector3d(1, 0.3, 0).normalized(),
                                       Eigen::Vector3d(0, 1, 0)};
  std::vector<RayHit> hits;
  world.castFan(Eigen::Vector3d::Zero(), dirs, 50, hits);
  ASSERT_EQ(hits.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(hits[k].distance, world.cast(Eigen::Vector3d::Zero(), dirs[k], 50).distance);
  }
}

}  // namespace
}  // namespace rvio::sensors
