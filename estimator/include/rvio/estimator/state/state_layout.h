// Where each error-state block lives in the error vector and the covariance.
//
//   nav        δp_IB_I (3) | δv_B (3) | δθ_IB (3) | δb_a (3) | δb_g (3)           offsets 0..14
//   camera     δp_BC_B (3) | δθ_BC (3)                                              always present
//   radar      δp_BR_B (3) | δθ_BR (3)                                              only if enabled
//   features   slot i: δμ_i (2, bearing tangent) | δρ_i (1, inverse distance)       last
//
// Perturbations (every Jacobian in this library follows them):
//   p ← p + δp, v_B ← v_B + δv, b ← b + δb, ρ ← ρ + δρ;
//   q_IB ← q_IB ⊗ Exp(δθ_IB), q_BC ← q_BC ⊗ Exp(δθ_BC), q_BR ← q_BR ⊗ Exp(δθ_BR)  (right/body side);
//   μ ← μ ⊞ δμ (math/bearing.h).
// Velocity is the plain body-frame velocity v_B = R_IBᵀ ṗ_IB_I (NOT ROVIO's negated MvM).
#pragma once

namespace rvio::estimator {

struct StateLayout {
  static constexpr int kPos = 0;
  static constexpr int kVel = 3;
  static constexpr int kAtt = 6;
  static constexpr int kAccBias = 9;
  static constexpr int kGyrBias = 12;
  static constexpr int kNavDim = 15;
  static constexpr int kCamPos = 15;
  static constexpr int kCamAtt = 18;
  static constexpr int kFeatureDim = 3;

  int num_features = 0;
  bool has_radar = false;

  StateLayout() = default;
  StateLayout(int features, bool radar) : num_features(features), has_radar(radar) {}

  /// δp_BR_B; only valid when has_radar.
  int radarPos() const { return has_radar ? 21 : -1; }
  /// δθ_BR; only valid when has_radar.
  int radarAtt() const { return has_radar ? 24 : -1; }
  int firstFeature() const { return has_radar ? 27 : 21; }
  /// First of the two bearing entries of feature slot i.
  int bearing(int i) const { return firstFeature() + kFeatureDim * i; }
  /// The inverse-distance entry of feature slot i.
  int invDistance(int i) const { return bearing(i) + 2; }
  int dim() const { return firstFeature() + kFeatureDim * num_features; }
};

}  // namespace rvio::estimator
