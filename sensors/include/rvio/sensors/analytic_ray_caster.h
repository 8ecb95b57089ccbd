// A RayCaster over analytic shapes (planes, rectangles, spheres), for testing sensor models
// without MuJoCo. Each shape may move rigidly: linear velocity of its reference point plus an
// angular velocity about it, so the hit point moves at v + ω × (p_hit − reference).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rvio/sensors/ray_caster.h"

namespace rvio::sensors {

struct RigidMotion {
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();  ///< velocity of the reference point, m/s
  Eigen::Vector3d w_I = Eigen::Vector3d::Zero();  ///< angular velocity, rad/s
};

/// A plane through `point_I` with normal `normal_I`. With half extents > 0 it is the rectangle
/// |(p − point)ᵀ axis_u| ≤ half_u, |(p − point)ᵀ axis_v| ≤ half_v (axis_v = normal × axis_u).
struct AnalyticPlane {
  Eigen::Vector3d point_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_I = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d axis_u_I = Eigen::Vector3d::UnitX();
  double half_u = 0.0;  ///< 0: unbounded
  double half_v = 0.0;  ///< 0: unbounded
  double reflectivity = 1.0;
  RigidMotion motion;  ///< about point_I
};

struct AnalyticSphere {
  Eigen::Vector3d center_I = Eigen::Vector3d::Zero();
  double radius = 1.0;
  double reflectivity = 1.0;
  RigidMotion motion;  ///< about center_I
};

class AnalyticRayCaster : public RayCaster {
 public:
  /// Returns the target id of the shape (planes and spheres share one numbering, in order added).
  int addPlane(const AnalyticPlane& plane);
  int addSphere(const AnalyticSphere& sphere);

  RayHit cast(const Eigen::Vector3d& origin_I, const Eigen::Vector3d& dir_I,
              double max_distance) const override;

 private:
  struct Shape {
    bool is_sphere = false;
    AnalyticPlane plane;
    AnalyticSphere sphere;
  };
  std::vector<Shape> shapes_;
};

}  // namespace rvio::sensors
