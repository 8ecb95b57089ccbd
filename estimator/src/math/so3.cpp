#include "rvio/estimator/math/so3.h"

#include <cmath>

namespace rvio::estimator {

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Quat expQuat(const Vec3& theta) {
  const double a = theta.norm();
  // sin(a/2)/a by its series below 1e-6 rad: avoids 0/0 and keeps full precision.
  const double half_sinc = a < 1e-6 ? 0.5 - a * a / 48.0 : std::sin(0.5 * a) / a;
  Quat q(std::cos(0.5 * a), half_sinc * theta.x(), half_sinc * theta.y(), half_sinc * theta.z());
  return q.normalized();
}

Vec3 logQuat(const Quat& q_in) {
  Quat q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // shortest rotation, angle in [0, π]
  const Vec3 v = q.vec();
  const double s = v.norm();
  // angle = 2 atan2(s, w) is accurate both near 0 and near π.
  const double angle = 2.0 * std::atan2(s, q.w());
  const double scale = s < 1e-9 ? 2.0 / q.w() : angle / s;
  return scale * v;
}

Mat3 rightJacobian(const Vec3& theta) {
  const double a = theta.norm();
  const Mat3 k = skew(theta);
  if (a < 1e-5) return Mat3::Identity() - 0.5 * k + k * k / 6.0;
  const double a2 = a * a;
  return Mat3::Identity() - (1.0 - std::cos(a)) / a2 * k + (a - std::sin(a)) / (a2 * a) * k * k;
}

Mat3 rightJacobianInverse(const Vec3& theta) {
  const double a = theta.norm();
  const Mat3 k = skew(theta);
  if (a < 1e-5) return Mat3::Identity() + 0.5 * k + k * k / 12.0;
  const double c = 1.0 / (a * a) - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
  return Mat3::Identity() + 0.5 * k + c * k * k;
}

Quat rotationBetween(const Vec3& from, const Vec3& to) {
  const Vec3 axis = from.cross(to);
  const double s = axis.norm();
  const double c = from.dot(to);
  if (s < 1e-12 && c < 0.0) {
    // Opposite vectors: any axis perpendicular to `from` works; take the most stable one.
    Vec3 ortho = from.unitOrthogonal();
    return expQuat(M_PI * ortho);
  }
  const double angle = std::atan2(s, c);
  if (s < 1e-12) return Quat::Identity();
  return expQuat(angle / s * axis);
}

}  // namespace rvio::estimator
