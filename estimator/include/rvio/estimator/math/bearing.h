// A unit bearing vector μ ∈ S², stored as a quaternion q with μ = q·e_z (so the tangent basis
// travels smoothly with the bearing and has no singular pole).
//
//   Tangent basis     N = [n₁ n₂] = [q·e_x, q·e_y]          (3×2, orthonormal, ⊥ μ)
//   ⊞  (2-DoF)        μ ⊞ δ :  q ← Exp(N δ) ⊗ q             (μ rotates about N δ)
//   dμ/dδ at δ = 0    M = −[μ]× N = [−n₂, n₁]
//   ⊟                 μ₁ ⊟ μ₀ = N₀ᵀ θ, θ = the least rotation vector taking μ₀ to μ₁
//                     (exact inverse of ⊞: (μ ⊞ δ) ⊟ μ = δ for |δ| < π).
#pragma once

#include <Eigen/Core>

#include "rvio/estimator/math/so3.h"

namespace rvio::estimator {

using Vec2 = Eigen::Vector2d;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using Mat23 = Eigen::Matrix<double, 2, 3>;

class Bearing {
 public:
  Bearing() = default;
  /// The bearing of a (non-zero) vector; the tangent basis is the least rotation from e_z.
  static Bearing fromVector(const Vec3& v);
  static Bearing fromQuaternion(const Quat& q) { return Bearing(q.normalized()); }

  Vec3 vector() const { return q_ * Vec3::UnitZ(); }
  const Quat& quaternion() const { return q_; }
  /// N: the tangent basis [q·e_x, q·e_y].
  Mat32 tangentBasis() const;
  /// M = dμ/dδ: how μ moves with a tangent perturbation δ.
  Mat32 derivative() const;

  Bearing boxPlus(const Vec2& delta) const;
  /// this ⊟ other: the tangent vector δ at `other` with other ⊞ δ = this.
  Vec2 boxMinus(const Bearing& other) const;
  /// Rotates the bearing (and its basis) by `q` on the left: μ ← q·μ.
  Bearing rotatedBy(const Quat& q) const { return Bearing((q * q_).normalized()); }

 private:
  explicit Bearing(const Quat& q) : q_(q) {}
  Quat q_ = Quat::Identity();
};

}  // namespace rvio::estimator
