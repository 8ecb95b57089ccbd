#include "rvio/sensors/analytic_ray_caster.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace rvio::sensors {

namespace {

// distance along the ray to the plane, or < 0
double intersectPlane(const AnalyticPlane& pl, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double denom = pl.normal_I.dot(d);
  if (std::abs(denom) < 1e-12) return -1.0;
  const double t = pl.normal_I.dot(pl.point_I - o) / denom;
  if (t <= 0.0) return -1.0;
  if (pl.half_u > 0.0 || pl.half_v > 0.0) {
    const Eigen::Vector3d rel = o + t * d - pl.point_I;
    const Eigen::Vector3d axis_v = pl.normal_I.cross(pl.axis_u_I);
    if (pl.half_u > 0.0 && std::abs(rel.dot(pl.axis_u_I)) > pl.half_u) return -1.0;
    if (pl.half_v > 0.0 && std::abs(rel.dot(axis_v)) > pl.half_v) return -1.0;
  }
  return t;
}

// nearest positive distance along the ray to the sphere surface, or < 0
double intersectSphere(const AnalyticSphere& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d oc = o - s.center_I;
  const double b = oc.dot(d);
  const double c = oc.squaredNorm() - s.radius * s.radius;
  const double disc = b * b - c;
  if (disc < 0.0) return -1.0;
  const double sq = std::sqrt(disc);
  if (-b - sq > 0.0) return -b - sq;
  if (-b + sq > 0.0) return -b + sq;  // origin inside the sphere
  return -1.0;
}

}  // namespace

int AnalyticRayCaster::addPlane(const AnalyticPlane& plane) {
  if (plane.normal_I.norm() < 1e-9) throw std::invalid_argument("AnalyticPlane: zero normal");
  Shape s;
  s.plane = plane;
  s.plane.normal_I.normalize();
  // make axis_u orthogonal to the normal
  Eigen::Vector3d u = plane.axis_u_I - plane.axis_u_I.dot(s.plane.normal_I) * s.plane.normal_I;
  if (u.norm() < 1e-9) u = s.plane.normal_I.unitOrthogonal();
  s.plane.axis_u_I = u.normalized();
  shapes_.push_back(s);
  return static_cast<int>(shapes_.size()) - 1;
}

int AnalyticRayCaster::addSphere(const AnalyticSphere& sphere) {
  if (!(sphere.radius > 0.0)) throw std::invalid_argument("AnalyticSphere: radius must be > 0");
  Shape s;
  s.is_sphere = true;
  s.sphere = sphere;
  shapes_.push_back(s);
  return static_cast<int>(shapes_.size()) - 1;
}

RayHit AnalyticRayCaster::cast(const Eigen::Vector3d& origin_I, const Eigen::Vector3d& dir_I,
                               double max_distance) const {
  RayHit best;
  for (size_t k = 0; k < shapes_.size(); ++k) {
    const Shape& s = shapes_[k];
    const double t = s.is_sphere ? intersectSphere(s.sphere, origin_I, dir_I)
                                 : intersectPlane(s.plane, origin_I, dir_I);
    if (t < 0.0 || t > max_distance || (best.hit() && t >= best.distance)) continue;
    best.distance = t;
    best.target_id = static_cast<int>(k);
    best.point_I = origin_I + t * dir_I;
    const Eigen::Vector3d ref = s.is_sphere ? s.sphere.center_I : s.plane.point_I;
    const RigidMotion& m = s.is_sphere ? s.sphere.motion : s.plane.motion;
    Eigen::Vector3d n = s.is_sphere ? (best.point_I - ref).normalized() : s.plane.normal_I;
    if (n.dot(dir_I) > 0.0) n = -n;  // face the ray origin
    best.normal_I = n;
    best.reflectivity = s.is_sphere ? s.sphere.reflectivity : s.plane.reflectivity;
    best.velocity_I = m.v_I + m.w_I.cross(best.point_I - ref);
  }
  return best;
}

}  // namespace rvio::sensors
