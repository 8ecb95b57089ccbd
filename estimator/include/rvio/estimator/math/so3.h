// SO(3) helpers on Hamilton quaternions (conventions.h): skew, Exp/Log and the right Jacobian.
//
//   Exp(θ) = rotation by |θ| about θ/|θ|;  Log(Exp(θ)) = θ for |θ| < π (the shortest vector).
//   Right Jacobian:  Exp(θ + δ) ≈ Exp(θ) ⊗ Exp(Jr(θ) δ)
//     Jr(θ) = I − (1 − cos a)/a² [θ]× + (a − sin a)/a³ [θ]×²,  a = |θ|.
//   Jr⁻¹(θ) = I + ½[θ]× + (1/a² − (1 + cos a)/(2 a sin a)) [θ]×².
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rvio::estimator {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// [v]× with [v]× w = v × w.
Mat3 skew(const Vec3& v);
/// Unit quaternion of the rotation vector θ.
Quat expQuat(const Vec3& theta);
/// Rotation vector of a unit quaternion, |result| ≤ π (the sign of q is irrelevant).
Vec3 logQuat(const Quat& q);
/// Right Jacobian of SO(3).
Mat3 rightJacobian(const Vec3& theta);
/// Inverse of the right Jacobian (|θ| < 2π).
Mat3 rightJacobianInverse(const Vec3& theta);
/// The rotation of least angle that takes unit vector `from` onto unit vector `to`
/// (about from×to; at exactly opposite vectors, about an axis perpendicular to `from`).
Quat rotationBetween(const Vec3& from, const Vec3& to);

}  // namespace rvio::estimator
