// The filter's mean (on its manifold) and the covariance of its error state (state_layout.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rvio/estimator/math/bearing.h"
#include "rvio/estimator/state/state_layout.h"
#include "rvio/core/messages.h"
#include "rvio/core/time.h"

namespace rvio::estimator {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

/// Position, velocity, attitude and IMU biases.
struct NavState {
  Vec3 p_IB_I = Vec3::Zero();  ///< body (IMU) position in the world
  Vec3 v_B = Vec3::Zero();     ///< body velocity w.r.t. the world, expressed in B
  Quat q_IB = Quat::Identity();
  Vec3 acc_bias = Vec3::Zero();  ///< b_a: f̃ = f + b_a + noise
  Vec3 gyr_bias = Vec3::Zero();  ///< b_g: ω̃ = ω + b_g + noise
};

/// One feature slot: a bearing in the camera frame and an inverse distance ρ = 1/d, d being the
/// Euclidean distance from the camera centre along the bearing (p_C = μ/ρ).
struct FeatureState {
  bool active = false;
  Bearing bearing;
  double inv_distance = 0.5;
  /// Tangent-space map δμ_now = warp · δμ_ref from the bearing when the feature's reference
  /// patch was taken to the current one: the product of the feature's F blocks since then
  /// (ROVIO's patch warping; not part of the error state).
  Eigen::Matrix2d warp = Eigen::Matrix2d::Identity();
};

struct FilterState {
  StateLayout layout;
  TimeNs t_ns = 0;
  NavState nav;
  SensorExtrinsics camera;  ///< q_BC, p_BC_B
  SensorExtrinsics radar;   ///< q_BR, p_BR_B; meaningful only if layout.has_radar
  std::vector<FeatureState> features;
  MatX P;  ///< error-state covariance, layout.dim() square

  FilterState() = default;
  explicit FilterState(const StateLayout& l);

  /// x ⊞ δ for an error vector of layout.dim() entries (inactive slots are left alone).
  FilterState boxPlus(const VecX& delta) const;
  /// In-place x ← x ⊞ δ (the covariance is untouched).
  void applyDelta(const VecX& delta);
  /// In-place x ← x ⊞ δ on feature slot i only (bearing and inverse distance; nothing if inactive).
  void applyFeatureDelta(int i, const VecX& delta);
  /// this ⊟ other: the error vector δ with other ⊞ δ = this (same layout).
  VecX boxMinus(const FilterState& other) const;

  /// Zeroes slot i's rows and columns and sets its own block (a fresh, independent feature).
  void resetFeatureCovariance(int i, double bearing_var, double inv_distance_var);
  /// Makes P exactly symmetric.
  void symmetrize();
  /// Deactivates slot i and zeroes its covariance.
  void removeFeature(int i);
  int activeFeatureCount() const;
};

/// Jacobian J of the covariance reset after an update moved the mean by δ* (x⁺ = x̂ ⊞ δ*):
/// δ⁺ = (x̂ ⊞ δ) ⊟ x⁺ ≈ J (δ − δ*). Identity for vector blocks, Jr(δθ*) for rotations and
/// N̂ᵀ Jr(N̂ δμ*) N̂ for bearings. P ← J P Jᵀ.
MatX resetJacobian(const FilterState& prior, const VecX& delta);

}  // namespace rvio::estimator
