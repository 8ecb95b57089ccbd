// The discrete IMU propagation model of one step of dt with a (bias-corrected) IMU input, and its
// exact Jacobians. Everything is robocentric where ROVIO is: position/attitude in the world,
// velocity in the body frame, features in the camera frame.
//
// With ω̂ = ω̃ − b_g, f̂ = f̃ − b_a, R = R_IB, g_I = (0, 0, −9.81):
//   p⁺ = p + dt R v_B                       (continuous: ṗ = R v_B)
//   v⁺ = v_B + dt (f̂ + Rᵀ g_I − ω̂ × v_B)   (v̇_B = f̂ + Rᵀg − ω̂×v_B)
//   q⁺ = q ⊗ Exp(ω̂ dt);  biases, extrinsics: random walks
// Camera motion (C rigidly attached at p_BC_B):  ω_C = R_CB ω̂,  v_C = R_CB (v_B + ω̂ × p_BC_B).
// Feature (bearing μ, inverse distance ρ, static point p_C = μ/ρ):
//   μ̇ = μ × ω_C − (I − μμᵀ) v_C ρ,  ρ̇ = ρ² μᵀ v_C   (ḋ = −μᵀ v_C)
//   discrete: μ⁺ = Exp(Ω dt) μ with Ω = −((I − μμᵀ) ω_C + ρ μ × v_C);  ρ⁺ = ρ + dt ρ² μᵀ v_C.
// Jacobians (derivations in propagation_model.cpp), with a = Ω dt and N the tangent basis:
//   ∂δμ⁺/∂δμ = I₂ + dt Nᵀ Jr(a) ∂Ω/∂μ M,  ∂Ω/∂μ = (μᵀω_C) I + μ ω_Cᵀ + ρ [v_C]×, ...
// Noise: one increment per error-state block, η ~ N(0, PSD·dt), entering like the state itself;
// the gyro increment η_θ enters as ω̂ dt + η_θ (attitude, velocity, every feature).
#pragma once

#include "rvio/estimator/propagation/process_noise.h"
#include "rvio/estimator/state/filter_state.h"

namespace rvio::estimator {

/// Angular and linear velocity of the camera, in C.
struct CameraMotion {
  Vec3 omega_C = Vec3::Zero();
  Vec3 v_C = Vec3::Zero();
};

CameraMotion cameraMotion(const Vec3& gyr_hat_B, const Vec3& v_B, const SensorExtrinsics& cam);

/// One mean step of a feature under a camera motion.
void propagateFeature(FeatureState& f, const CameraMotion& m, double dt);

/// One mean step of the whole state with raw IMU readings (biases are removed inside).
void propagateMean(FilterState& x, const Vec3& acc_raw, const Vec3& gyr_raw, double dt);

/// Exact Jacobians of propagateMean at x: F = ∂δx⁺/∂δx, G = ∂δx⁺/∂η (both dim × dim; G maps
/// the per-block noise increments, see the header comment).
void propagationJacobians(const FilterState& x, const Vec3& acc_raw, const Vec3& gyr_raw,
                          double dt, MatX& F, MatX& G);

/// Diagonal PSD vector (dim) of the noise increments; blocks that are not estimated (camera
/// extrinsics when `estimate_camera_extrinsics` is false, inactive feature slots) get zero.
VecX noiseDensities(const FilterState& x, const ProcessNoise& n, bool estimate_camera_extrinsics);

/// P ← F P Fᵀ + G diag(psd·dt) Gᵀ, using the sparsity of F and G produced by
/// propagationJacobians (rows of identity, feature rows coupled to v, b_g, camera, own slot).
void propagateCovariance(FilterState& x, const MatX& F, const MatX& G, const VecX& psd, double dt);

}  // namespace rvio::estimator
