#include "rvio/estimator/camera/pinhole_camera.h"

namespace rvio::estimator {

std::optional<Vec2> PinholeCamera::project(const Vec3& p, Mat23* jacobian) const {
  if (!(p.z() > kMinZ * p.norm()) || !p.allFinite()) return std::nullopt;
  const double iz = 1.0 / p.z();
  const Vec2 px(k_.fx * p.x() * iz + k_.cx, k_.fy * p.y() * iz + k_.cy);
  if (jacobian) {
    *jacobian << k_.fx * iz, 0.0, -k_.fx * p.x() * iz * iz, 0.0, k_.fy * iz,
        -k_.fy * p.y() * iz * iz;
  }
  return px;
}

std::optional<Vec2> PinholeCamera::projectBearing(const Bearing& mu,
                                                  Eigen::Matrix2d* jacobian) const {
  Mat23 j;
  const std::optional<Vec2> px = project(mu.vector(), jacobian ? &j : nullptr);
  if (px && jacobian) *jacobian = j * mu.derivative();
  return px;
}

Vec3 PinholeCamera::unproject(const Vec2& px) const {
  return Vec3((px.x() - k_.cx) / k_.fx, (px.y() - k_.cy) / k_.fy, 1.0).normalized();
}

bool PinholeCamera::inImage(const Vec2& px, double margin) const {
  return px.x() >= margin && px.y() >= margin && px.x() <= k_.width - 1 - margin &&
         px.y() <= k_.height - 1 - margin;
}

}  // namespace rvio::estimator
