// World query for ray-casting sensors (the radar): what a ray from a point along a direction hits.
//
// sensors/ models depend on this interface only; sim/ implements it with MuJoCo (MujocoRayCaster),
// tests with analytic shapes (AnalyticRayCaster). Everything is in the world frame I.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rvio::sensors {

/// The first surface a ray meets.
struct RayHit {
  double distance = -1.0;  ///< m along the (unit) ray; < 0 means no hit
  int target_id = -1;      ///< which object (e.g. MuJoCo geom id); -1 on a miss
  double reflectivity = 0.0;  ///< radar reflectivity of the surface, linear (1 = reference)
  Eigen::Vector3d point_I = Eigen::Vector3d::Zero();
  /// Unit surface normal at the hit, facing the ray origin; zero when the caster cannot tell.
  Eigen::Vector3d normal_I = Eigen::Vector3d::Zero();
  /// World velocity of the surface point that was hit (zero for static geometry), m/s.
  Eigen::Vector3d velocity_I = Eigen::Vector3d::Zero();

  bool hit() const { return distance >= 0.0; }
  bool hasNormal() const { return normal_I.squaredNorm() > 0.5; }
};

class RayCaster {
 public:
  virtual ~RayCaster() = default;

  /// Casts one ray from `origin_I` along the unit vector `dir_I`; surfaces farther than
  /// `max_distance` are misses.
  virtual RayHit cast(const Eigen::Vector3d& origin_I, const Eigen::Vector3d& dir_I,
                      double max_distance) const = 0;

  /// Casts a fan of rays from one origin. `hits` is resized to `dirs_I.size()`. The default loops
  /// over cast(); implementations may share work between rays or run them in parallel.
  virtual void castFan(const Eigen::Vector3d& origin_I, const std::vector<Eigen::Vector3d>& dirs_I,
                       double max_distance, std::vector<RayHit>& hits) const {
    hits.resize(dirs_I.size());
    for (size_t k = 0; k < dirs_I.size(); ++k) hits[k] = cast(origin_I, dirs_I[k], max_distance);
  }
};

}  // namespace rvio::sensors
