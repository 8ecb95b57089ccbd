// Derivations of the Jacobians (the header states the model and conventions).
//
// Attitude:  q Exp(δθ) Exp((ω̂ − δb_g)dt) = q Exp(ω̂dt) Exp(δθ⁺)
//            ⇒ δθ⁺ = Exp(ω̂dt)ᵀ δθ − Jr(ω̂dt) dt δb_g.
// Velocity:  (R Exp(δθ))ᵀ g ≈ Rᵀg + [Rᵀg]× δθ;  −(ω̂ − δb_g) × v = −ω̂ × v − [v]× δb_g.
// Position:  R Exp(δθ) v ≈ R v − R [v]× δθ.
// Bearing:   with a = Ω dt, μ⁺ = Exp(a) μ and the basis carried along (N⁺ = Exp(a) N),
//            δμ⁺ = Mᵀ M δμ − Mᵀ[μ]× Jr(a) da = δμ + Nᵀ Jr(a) da   (Mᵀ[μ]× = −Nᵀ),
//            dΩ = [(μᵀω_C) I + μ ω_Cᵀ + ρ[v_C]×] M δμ − (μ × v_C) δρ − (I − μμᵀ) dω_C − ρ[μ]× dv_C.
// Camera:    R_CB = Exp(−δφ) R̂_CB ⇒ d(R_CB x) = [R_CB x]× δφ;  dω̂ = −δb_g.
// Noise:     the gyro increment acts as −δb_g·dt, the accelerometer increment as −δb_a·dt, so
//            G's attitude and velocity columns are −F's bias columns / dt; the rest is identity.
#include "rvio/estimator/propagation/propagation_model.h"

#include <vector>

#include "rvio/core/conventions.h"

namespace rvio::estimator {

namespace {
using L = StateLayout;
const Vec3 kGravityI(0.0, 0.0, -kGravity);
}  // namespace

CameraMotion cameraMotion(const Vec3& gyr_hat_B, const Vec3& v_B, const SensorExtrinsics& cam) {
  const Mat3 r_cb = cam.q_BS.conjugate().toRotationMatrix();
  CameraMotion m;
  m.omega_C = r_cb * gyr_hat_B;
  m.v_C = r_cb * (v_B + gyr_hat_B.cross(cam.p_BS_B));
  return m;
}

void propagateFeature(FeatureState& f, const CameraMotion& m, double dt) {
  const Vec3 mu = f.bearing.vector();
  const double rho = f.inv_distance;
  const Mat3 p_mu = Mat3::Identity() - mu * mu.transpose();
  const Vec3 omega = -(p_mu * m.omega_C + rho * mu.cross(m.v_C));
  f.bearing = f.bearing.rotatedBy(expQuat(omega * dt));
  f.inv_distance = rho + dt * rho * rho * mu.dot(m.v_C);
}

void propagateMean(FilterState& x, const Vec3& acc_raw, const Vec3& gyr_raw, double dt) {
  NavState& n = x.nav;
  const Vec3 w = gyr_raw - n.gyr_bias;
  const Vec3 f = acc_raw - n.acc_bias;
  const CameraMotion m = cameraMotion(w, n.v_B, x.camera);
  const Mat3 r = n.q_IB.toRotationMatrix();
  const Vec3 v = n.v_B;
  n.p_IB_I += dt * r * v;
  n.v_B = v + dt * (f + r.transpose() * kGravityI - w.cross(v));
  n.q_IB = (n.q_IB * expQuat(w * dt)).normalized();
  for (FeatureState& feat : x.features) {
    if (feat.active) propagateFeature(feat, m, dt);
  }
}

void propagationJacobians(const FilterState& x, const Vec3& acc_raw, const Vec3& gyr_raw,
                          double dt, MatX& F, MatX& G) {
  const StateLayout& l = x.layout;
  const int n = l.dim();
  F.setIdentity(n, n);
  const NavState& s = x.nav;
  const Vec3 w = gyr_raw - s.gyr_bias;
  const Mat3 r = s.q_IB.toRotationMatrix();
  const Vec3& v = s.v_B;

  F.block<3, 3>(L::kPos, L::kVel) = dt * r;
  F.block<3, 3>(L::kPos, L::kAtt) = -dt * r * skew(v);
  F.block<3, 3>(L::kVel, L::kVel) = Mat3::Identity() - dt * skew(w);
  F.block<3, 3>(L::kVel, L::kAtt) = dt * skew(r.transpose() * kGravityI);
  F.block<3, 3>(L::kVel, L::kAccBias) = -dt * Mat3::Identity();
  F.block<3, 3>(L::kVel, L::kGyrBias) = -dt * skew(v);
  F.block<3, 3>(L::kAtt, L::kAtt) = expQuat(w * dt).toRotationMatrix().transpose();
  F.block<3, 3>(L::kAtt, L::kGyrBias) = -dt * rightJacobian(w * dt);

  // Camera motion w.r.t. v_B, b_g, p_BC_B, θ_BC.
  const CameraMotion m = cameraMotion(w, v, x.camera);
  const Mat3 r_cb = x.camera.q_BS.conjugate().toRotationMatrix();
  const Mat3 dwc_dbg = -r_cb;
  const Mat3 dvc_dv = r_cb;
  const Mat3 dvc_dbg = r_cb * skew(x.camera.p_BS_B);
  const Mat3 dvc_dpc = r_cb * skew(w);
  const Mat3 dwc_dphi = skew(m.omega_C);
  const Mat3 dvc_dphi = skew(m.v_C);

  for (int i = 0; i < l.num_features; ++i) {
    const FeatureState& f = x.features[i];
    if (!f.active) continue;
    const int b = l.bearing(i);
    const int d = l.invDistance(i);
    const Vec3 mu = f.bearing.vector();
    const double rho = f.inv_distance;
    const Mat32 nb = f.bearing.tangentBasis();
    const Mat32 mb = f.bearing.derivative();
    const Mat3 p_mu = Mat3::Identity() - mu * mu.transpose();
    const Vec3 omega = -(p_mu * m.omega_C + rho * mu.cross(m.v_C));
    // δμ⁺ = δμ + dt Nᵀ Jr(a) dΩ
    const Mat23 k = dt * nb.transpose() * rightJacobian(omega * dt);
    const Mat3 dom_dmu = mu.dot(m.omega_C) * Mat3::Identity() + mu * m.omega_C.transpose() +
                         rho * skew(m.v_C);
    const Vec3 dom_drho = -mu.cross(m.v_C);
    const Mat3 dom_dwc = -p_mu;
    const Mat3 dom_dvc = -rho * skew(mu);
    F.block<2, 2>(b, b) = Eigen::Matrix2d::Identity() + k * dom_dmu * mb;
    F.block<2, 1>(b, d) = k * dom_drho;
    F.block<2, 3>(b, L::kVel) = k * dom_dvc * dvc_dv;
    F.block<2, 3>(b, L::kGyrBias) = k * (dom_dwc * dwc_dbg + dom_dvc * dvc_dbg);
    F.block<2, 3>(b, L::kCamPos) = k * dom_dvc * dvc_dpc;
    F.block<2, 3>(b, L::kCamAtt) = k * (dom_dwc * dwc_dphi + dom_dvc * dvc_dphi);
    // ρ⁺ = ρ + dt ρ² μᵀ v_C
    const Eigen::RowVector3d dr_dvc = dt * rho * rho * mu.transpose();
    F(d, d) = 1.0 + 2.0 * dt * rho * mu.dot(m.v_C);
    F.block<1, 2>(d, b) = dt * rho * rho * m.v_C.transpose() * mb;
    F.block<1, 3>(d, L::kVel) = dr_dvc * dvc_dv;
    F.block<1, 3>(d, L::kGyrBias) = dr_dvc * dvc_dbg;
    F.block<1, 3>(d, L::kCamPos) = dr_dvc * dvc_dpc;
    F.block<1, 3>(d, L::kCamAtt) = dr_dvc * dvc_dphi;
  }

  G.setIdentity(n, n);
  G.middleCols<3>(L::kAtt) = -F.middleCols<3>(L::kGyrBias) / dt;
  G.middleCols<3>(L::kVel) = -F.middleCols<3>(L::kAccBias) / dt;
  // ... except the biases' own identity rows, which are not driven by the white noises.
  G.block<3, 3>(L::kGyrBias, L::kAtt).setZero();
  G.block<3, 3>(L::kAccBias, L::kVel).setZero();
}

VecX noiseDensities(const FilterState& x, const ProcessNoise& q, bool estimate_camera_extrinsics) {
  const StateLayout& l = x.layout;
  VecX psd = VecX::Zero(l.dim());
  psd.segment<3>(L::kPos).setConstant(q.pos);
  psd.segment<3>(L::kVel).setConstant(q.vel);
  psd.segment<3>(L::kAtt).setConstant(q.att);
  psd.segment<3>(L::kAccBias).setConstant(q.acc_bias);
  psd.segment<3>(L::kGyrBias).setConstant(q.gyr_bias);
  if (estimate_camera_extrinsics) {
    psd.segment<3>(L::kCamPos).setConstant(q.cam_pos);
    psd.segment<3>(L::kCamAtt).setConstant(q.cam_att);
  }
  if (l.has_radar) {
    psd.segment<3>(l.radarPos()).setConstant(q.radar_pos);
    psd.segment<3>(l.radarAtt()).setConstant(q.radar_att);
  }
  for (int i = 0; i < l.num_features; ++i) {
    if (!x.features[i].active) continue;
    psd.segment<2>(l.bearing(i)).setConstant(q.bearing);
    psd(l.invDistance(i)) = q.inv_distance;
  }
  return psd;
}

namespace {

// F·A for the F of propagationJacobians: nav rows mix the nav rows of A, calibration rows are
// identity, a feature's rows mix nav, camera and its own rows.
/// out = F A. F is the identity on the rows it does not mix (camera/radar extrinsics, empty
/// slots), so out copies A's rows there: only those rows are copied, not all of A first.
/// out must not alias A.
void multiplyTransition(const FilterState& x, const MatX& F, const MatX& A, MatX& out) {
  const StateLayout& l = x.layout;
  out.resize(A.rows(), A.cols());
  out.topRows<L::kNavDim>().noalias() =
      F.topLeftCorner<L::kNavDim, L::kNavDim>() * A.topRows<L::kNavDim>();
  const int extrinsics = l.firstFeature() - L::kNavDim;
  out.middleRows(L::kNavDim, extrinsics) = A.middleRows(L::kNavDim, extrinsics);
  for (int i = 0; i < l.num_features; ++i) {
    const int b = l.bearing(i);
    if (!x.features[i].active) {
      out.middleRows<3>(b) = A.middleRows<3>(b);
      continue;
    }
    out.middleRows<3>(b).noalias() =
        F.block<3, L::kNavDim>(b, 0) * A.topRows<L::kNavDim>() +
        F.block<3, 6>(b, L::kCamPos) * A.middleRows<6>(L::kCamPos) +
        F.block<3, 3>(b, b) * A.middleRows<3>(b);
  }
}

/// P += G_v diag(q) G_vᵀ, G_v = G's velocity and attitude columns. Only the rows where G_v is not
/// zero (velocity, attitude, active features) enter Eigen's GEMM: in every other entry the GEMM
/// adds a sum of ±0 products that starts from +0, i.e. exactly +0, which is what is added there.
/// The same bits as the dense product (depth 6 < Eigen's peeling of 8: each entry is summed in
/// order in every kernel path); the dense product if G_v q is not finite or the block too small
/// for Eigen's GEMM (which it then would not use).
void addVelocityAttitudeNoise(MatX& P, const Eigen::Matrix<double, Eigen::Dynamic, 6>& gv,
                              const Eigen::Matrix<double, 6, 1>& q6) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < gv.rows(); ++i) {
    if ((gv.row(i).array() != 0.0).any()) rows.push_back(i);
  }
  const auto m = static_cast<Eigen::Index>(rows.size());
  constexpr Eigen::Index kGemmFrom = 20;  // Eigen's EIGEN_GEMM_TO_COEFFBASED_THRESHOLD
  // (a non-finite G_v q would turn the skipped ±0 products into NaN)
  if (!(gv * q6.asDiagonal()).allFinite() || 6 + 2 * m < kGemmFrom) {
    P.noalias() += gv * q6.asDiagonal() * gv.transpose();
    return;
  }
  const Eigen::Matrix<double, Eigen::Dynamic, 6> g = gv(rows, Eigen::all);
  MatX block = P(rows, rows);
  block.noalias() += g * q6.asDiagonal() * g.transpose();
  P.array() += 0.0;  // what the GEMM adds outside the block (turns −0 into +0)
  P(rows, rows) = block;
}

}  // namespace

void propagateCovariance(FilterState& x, const MatX& F, const MatX& G, const VecX& psd,
                         double dt) {
  MatX fp;
  multiplyTransition(x, F, x.P, fp);
  const MatX fp_t = fp.transpose();
  multiplyTransition(x, F, fp_t, x.P);  // F (F P)ᵀ straight into P
  // G = I except its attitude and velocity columns: Q = Σ_blocks G_b (psd_b dt) G_bᵀ.
  VecX diag = psd * dt;
  diag.segment<6>(L::kVel).setZero();
  x.P.diagonal() += diag;
  const Eigen::Matrix<double, Eigen::Dynamic, 6> gv = G.middleCols<6>(L::kVel);
  const Eigen::Matrix<double, 6, 1> q6 = psd.segment<6>(L::kVel) * dt;
  addVelocityAttitudeNoise(x.P, gv, q6);
  x.symmetrize();
}

}  // namespace rvio::estimator
