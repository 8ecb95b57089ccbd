// The radar voxel map: insertion caps and spacing, hashing of negative coordinates, pruning by
// range, and depth initialisation from a wall (distance from the camera, occlusion erasure,
// minimum point count, fallback).
#include "rvio/estimator/radar/voxel_map.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rvio::estimator::radar {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

TEST(VoxelMap, CapsPointsPerVoxelAndKeepsMinimumSpacing) {
  VoxelMap map;
  // 27 points 0.06 m apart inside one voxel [0, 0.25)^3: only 20 fit
  int accepted = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k)
        accepted += map.insert(Vector3d(0.02 + 0.06 * i, 0.02 + 0.06 * j, 0.02 + 0.06 * k));
    }
  }
  EXPECT_EQ(accepted, 20);
  EXPECT_EQ(map.voxelCount(), 1u);
  EXPECT_EQ(map.pointCount(), 20u);

  VoxelMap spaced;
  EXPECT_TRUE(spaced.insert(Vector3d(1.1, 1.1, 1.1)));
  EXPECT_FALSE(spaced.insert(Vector3d(1.13, 1.1, 1.1)));  // 0.03 m: too close
  EXPECT_TRUE(spaced.insert(Vector3d(1.16, 1.1, 1.1)));   // 0.06 m
  EXPECT_FALSE(spaced.insert(Vector3d(NAN, 1.1, 1.1)));
  EXPECT_EQ(spaced.pointCount(), 2u);
  const Voxel* v = spaced.find(Vector3d(1.0, 1.0, 1.0));
  ASSERT_NE(v, nullptr);
  EXPECT_NEAR((v->mean() - Vector3d(1.13, 1.1, 1.1)).norm(), 0.0, 1e-12);
}

TEST(VoxelMap, KeysFloorNegativeCoordinates) {
  const VoxelMap map;
  const VoxelKey k = map.keyOf(Vector3d(-0.01, 0.26, -0.25));
  EXPECT_EQ(k.x, -1);
  EXPECT_EQ(k.y, 1);
  EXPECT_EQ(k.z, -1);
}

TEST(VoxelMap, PrunesVoxelsFarFromTheBody) {
  VoxelMap map;
  const Vector3d body(100.0, -50.0, 3.0);
  map.insert(body + Vector3d(5.0, 0.0, 0.0));
  map.insert(body + Vector3d(0.0, 19.5, 0.0));
  map.insert(body + Vector3d(0.0, 0.0, -20.6));
  map.insert(body + Vector3d(-25.0, 0.0, 0.0));
  EXPECT_EQ(map.pruneFarFrom(body), 2u);
  EXPECT_EQ(map.voxelCount(), 2u);
  EXPECT_NE(map.find(body + Vector3d(5.0, 0.0, 0.0)), nullptr);
  EXPECT_EQ(map.find(body + Vector3d(-25.0, 0.0, 0.0)), nullptr);
}

// Camera at (10, -3, 2) looking along world +x (C: x right = -y_I, y down = -z_I, z = +x_I).
CameraPose cameraLookingAlongX() {
  Eigen::Matrix3d R_IC;
  R_IC.col(0) = -Vector3d::UnitY();
  R_IC.col(1) = -Vector3d::UnitZ();
  R_IC.col(2) = Vector3d::UnitX();
  return {Eigen::Quaterniond(R_IC), Vector3d(10.0, -3.0, 2.0)};
}

// A grid of points 0.07 m apart on the plane x = x_wall, |y + 3|, |z - 2| <= half_extent.
void addWall(VoxelMap& map, double x_wall, double half_extent) {
  for (double dy = -half_extent; dy <= half_extent; dy += 0.07) {
    for (double dz = -half_extent; dz <= half_extent; dz += 0.07) {
      map.insert(Vector3d(x_wall, -3.0 + dy, 2.0 + dz));
    }
  }
}

TEST(VoxelMap, WallFiveMetresAheadInitialisesFiveMetresFromTheCamera) {
  VoxelMap map;
  addWall(map, 15.0, 3.0);
  const PinholeIntrinsics camera;
  const CameraPose pose = cameraLookingAlongX();
  const Vector2d centre(camera.cx, camera.cy);
  const Vector2d off(camera.cx + 80.0, camera.cy - 50.0);
  const auto d = map.initialDistances({centre, off}, camera, pose);
  ASSERT_TRUE(d[0].has_value());
  EXPECT_NEAR(*d[0], 5.0, map.config().leaf_m);
  // off-centre: the range along that ray, 5 / cos(angle to the axis) (the nearest voxel of the
  // ±24 px patch is a little nearer on a slanted view, hence the small offset)
  const double ray =
      5.0 *
      Vector3d((off.x() - camera.cx) / camera.fx, (off.y() - camera.cy) / camera.fy, 1.0).norm();
  ASSERT_TRUE(d[1].has_value());
  EXPECT_NEAR(*d[1], ray, map.config().leaf_m);
  // the world origin is ~15.4 m from the wall: a norm of the world point would be far off
  EXPECT_GT(std::abs(Vector3d(15.0, -3.0, 2.0).norm() - *d[0]), 5.0);
}

TEST(VoxelMap, FartherCandidatesAreErasedAsOccluded) {
  VoxelMap map;
  addWall(map, 15.0, 3.0);
  addWall(map, 18.0, 1.0);  // behind the wall, in the centre patch
  const PinholeIntrinsics camera;
  const Vector3d behind(18.0, -3.0, 2.0);
  ASSERT_NE(map.find(behind), nullptr);
  const size_t before = map.voxelCount();
  const auto d =
      map.initialDistances({Vector2d(camera.cx, camera.cy)}, camera, cameraLookingAlongX());
  ASSERT_TRUE(d[0].has_value());
  EXPECT_NEAR(*d[0], 5.0, map.config().leaf_m);
  EXPECT_EQ(map.find(behind), nullptr);
  EXPECT_LT(map.voxelCount(), before);
  EXPECT_NE(map.find(Vector3d(15.0, -3.0, 2.0)), nullptr);  // the chosen wall stays
  // a point behind the wall outside every queried patch stays
  EXPECT_NE(map.find(Vector3d(18.0, -3.0 - 0.98, 2.0 + 0.98)), nullptr);
}

TEST(VoxelMap, NeedsTheMinimumPointCountAndFallsBackOtherwise) {
  const PinholeIntrinsics camera;
  const CameraPose pose = cameraLookingAlongX();
  const Vector2d centre(camera.cx, camera.cy);
  // four points in the voxel straight ahead at ~3 m: not enough, nothing else -> fallback
  VoxelMap map;
  const Vector3d base(13.01, -3.2, 1.8);
  for (int i = 0; i < 4; ++i) map.insert(base + Vector3d(0.06 * i, 0.0, 0.0));
  EXPECT_FALSE(map.initialDistances({centre}, camera, pose)[0].has_value());
  // the fifth point makes it usable
  map.insert(base + Vector3d(0.0, 0.1, 0.0));
  const auto d = map.initialDistances({centre}, camera, pose);
  ASSERT_TRUE(d[0].has_value());
  EXPECT_NEAR(*d[0], 3.0, map.config().leaf_m);
  // a pixel whose patch sees no voxel: fallback
  EXPECT_FALSE(map.initialDistances({Vector2d(10.0, 10.0)}, camera, pose)[0].has_value());
  // a voxel behind the camera is never a candidate
  VoxelMap behind;
  for (int i = 0; i < 6; ++i) behind.insert(Vector3d(7.0 + 0.06 * i, -3.1, 1.9));
  EXPECT_FALSE(behind.initialDistances({centre}, camera, pose)[0].has_value());
}

}  // namespace
}  // namespace rvio::estimator::radar
