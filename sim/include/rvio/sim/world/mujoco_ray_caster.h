// sensors::RayCaster on a MuJoCo model: the same hits as mj_ray (same geom filters, same
// mju_rayGeom / mj_rayMesh / mj_rayHfield tests), plus what mj_ray does not give: the surface
// normal (primitive geoms), the reflectivity (geom_user[gid * nuser_geom + 0]) and the world
// velocity of the hit point (mj_objectVelocity: v + ω × (p_hit − geom_xpos)).
//
// Speed: mj_ray tests every geom (~7 ns per geom per ray, no spatial structure in 2.2.2). Static
// geoms (welded to the world, not mocap) are instead put once into a uniform 2-D grid over x–y
// (by their bounding spheres); a ray walks the cells it crosses in order of distance and stops at
// the first cell that ends beyond its nearest hit. Unbounded static geoms (planes, height
// fields, very large geoms) and moving geoms are tested on every ray.
//
// Filters, as mj_ray with geomgroup = `groups` and bodyexclude = `exclude_body`: geoms of an
// excluded group (the quadrotor's group 3 by default), of the excluded body, or invisible
// (rgba or material alpha 0) are never hit.
// Not thread-safe: a cast uses per-caster scratch space.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "rvio/sensors/ray_caster.h"

namespace rvio::sim {

struct MujocoRayCasterOptions {
  std::array<bool, 6> groups{true, true, true, false, false, false};  ///< geom groups rays see
  int exclude_body = -1;              ///< body id whose geoms are skipped (−1: none)
  double cell_m = 2.0;                ///< grid cell size (enlarged to keep ≤ 512² cells)
  double default_reflectivity = 1.0;  ///< when the model has no geom user data
  bool use_grid = true;               ///< false: test every geom on every ray (as mj_ray)
};

class MujocoRayCaster : public sensors::RayCaster {
 public:
  /// `data` must be forwarded (geom_xpos/xmat; cvel for velocities). Static geoms are read now.
  MujocoRayCaster(const mjModel* model, const mjData* data, const MujocoRayCasterOptions& options = {});

  /// The state to cast in (same model); moving geoms are read from it on every cast.
  void setData(const mjData* data) { data_ = data; }

  sensors::RayHit cast(const Eigen::Vector3d& origin_I, const Eigen::Vector3d& dir_I,
                       double max_distance) const override;

  int gridCells() const { return nx_ * ny_; }
  int staticGridGeoms() const { return static_cast<int>(grid_geoms_.size()); }
  int alwaysTestedGeoms() const { return static_cast<int>(always_.size()); }

 private:
  // distance along the ray to geom g, or < 0
  double rayGeom(int g, const mjtNum pnt[3], const mjtNum vec[3]) const;
  void testGeom(int g, const mjtNum pnt[3], const mjtNum vec[3], double& best, int& best_g) const;
  void walkGrid(const mjtNum pnt[3], const mjtNum vec[3], double max_distance, double& best,
                int& best_g) const;
  Eigen::Vector3d normalAt(int g, const Eigen::Vector3d& p_I) const;  // zero if unknown

  const mjModel* model_;
  const mjData* data_;
  MujocoRayCasterOptions options_;
  std::vector<int> always_;      // tested on every ray
  std::vector<int> grid_geoms_;  // static bounded geoms in the grid
  std::vector<std::vector<int>> cells_;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<char> is_static_;
  mutable std::vector<uint32_t> stamp_;  // per geom: the ray that last tested it
  mutable uint32_t ray_counter_ = 0;
};

}  // namespace rvio::sim
