#include "rvio/estimator/math/bearing.h"

namespace rvio::estimator {

Bearing Bearing::fromVector(const Vec3& v) {
  return Bearing(rotationBetween(Vec3::UnitZ(), v.normalized()));
}

Mat32 Bearing::tangentBasis() const {
  const Mat3 r = q_.toRotationMatrix();
  return r.leftCols<2>();
}

Mat32 Bearing::derivative() const {
  const Mat3 r = q_.toRotationMatrix();
  Mat32 m;
  m.col(0) = -r.col(1);
  m.col(1) = r.col(0);
  return m;
}

Bearing Bearing::boxPlus(const Vec2& delta) const {
  return Bearing((expQuat(tangentBasis() * delta) * q_).normalized());
}

Vec2 Bearing::boxMinus(const Bearing& other) const {
  const Vec3 theta = logQuat(rotationBetween(other.vector(), vector()));
  return other.tangentBasis().transpose() * theta;
}

}  // namespace rvio::estimator
