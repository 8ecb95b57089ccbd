#include "rvio/estimator/state/filter_state.h"

#include <algorithm>

namespace rvio::estimator {

namespace {
using L = StateLayout;

Quat rightPlus(const Quat& q, const Vec3& d) { return (q * expQuat(d)).normalized(); }
Vec3 rightMinus(const Quat& a, const Quat& b) { return logQuat(b.conjugate() * a); }
}  // namespace

FilterState::FilterState(const StateLayout& l)
    : layout(l), features(l.num_features), P(MatX::Zero(l.dim(), l.dim())) {}

FilterState FilterState::boxPlus(const VecX& delta) const {
  FilterState out = *this;
  out.applyDelta(delta);
  return out;
}

void FilterState::applyDelta(const VecX& d) {
  nav.p_IB_I += d.segment<3>(L::kPos);
  nav.v_B += d.segment<3>(L::kVel);
  nav.q_IB = rightPlus(nav.q_IB, d.segment<3>(L::kAtt));
  nav.acc_bias += d.segment<3>(L::kAccBias);
  nav.gyr_bias += d.segment<3>(L::kGyrBias);
  camera.p_BS_B += d.segment<3>(L::kCamPos);
  camera.q_BS = rightPlus(camera.q_BS, d.segment<3>(L::kCamAtt));
  if (layout.has_radar) {
    radar.p_BS_B += d.segment<3>(layout.radarPos());
    radar.q_BS = rightPlus(radar.q_BS, d.segment<3>(layout.radarAtt()));
  }
  for (int i = 0; i < layout.num_features; ++i) applyFeatureDelta(i, d);
}

void FilterState::applyFeatureDelta(int i, const VecX& d) {
  FeatureState& f = features[i];
  if (!f.active) return;
  f.bearing = f.bearing.boxPlus(d.segment<2>(layout.bearing(i)));
  f.inv_distance += d(layout.invDistance(i));
}

VecX FilterState::boxMinus(const FilterState& o) const {
  VecX d = VecX::Zero(layout.dim());
  d.segment<3>(L::kPos) = nav.p_IB_I - o.nav.p_IB_I;
  d.segment<3>(L::kVel) = nav.v_B - o.nav.v_B;
  d.segment<3>(L::kAtt) = rightMinus(nav.q_IB, o.nav.q_IB);
  d.segment<3>(L::kAccBias) = nav.acc_bias - o.nav.acc_bias;
  d.segment<3>(L::kGyrBias) = nav.gyr_bias - o.nav.gyr_bias;
  d.segment<3>(L::kCamPos) = camera.p_BS_B - o.camera.p_BS_B;
  d.segment<3>(L::kCamAtt) = rightMinus(camera.q_BS, o.camera.q_BS);
  if (layout.has_radar) {
    d.segment<3>(layout.radarPos()) = radar.p_BS_B - o.radar.p_BS_B;
    d.segment<3>(layout.radarAtt()) = rightMinus(radar.q_BS, o.radar.q_BS);
  }
  for (int i = 0; i < layout.num_features; ++i) {
    if (!features[i].active || !o.features[i].active) continue;
    d.segment<2>(layout.bearing(i)) = features[i].bearing.boxMinus(o.features[i].bearing);
    d(layout.invDistance(i)) = features[i].inv_distance - o.features[i].inv_distance;
  }
  return d;
}

void FilterState::resetFeatureCovariance(int i, double bearing_var, double inv_distance_var) {
  const int b = layout.bearing(i);
  P.middleRows(b, L::kFeatureDim).setZero();
  P.middleCols(b, L::kFeatureDim).setZero();
  P(b, b) = bearing_var;
  P(b + 1, b + 1) = bearing_var;
  P(b + 2, b + 2) = inv_distance_var;
}

void FilterState::symmetrize() {
  // In place, each pair once: the same 0.5 (a + b) as 0.5 (P + Pᵀ) without a temporary; in
  // 16 x 16 tiles so the transposed side stays in cache.
  constexpr Eigen::Index kTile = 16;
  const Eigen::Index n = P.rows();
  for (Eigen::Index c0 = 0; c0 < n; c0 += kTile) {
    for (Eigen::Index r0 = c0; r0 < n; r0 += kTile) {
      for (Eigen::Index c = c0; c < std::min(c0 + kTile, n); ++c) {
        for (Eigen::Index r = std::max(r0, c + 1); r < std::min(r0 + kTile, n); ++r) {
          const double v = 0.5 * (P(r, c) + P(c, r));
          P(r, c) = v;
          P(c, r) = v;
        }
      }
    }
  }
}

void FilterState::removeFeature(int i) {
  features[i].active = false;
  resetFeatureCovariance(i, 0.0, 0.0);
}

int FilterState::activeFeatureCount() const {
  int n = 0;
  for (const FeatureState& f : features) n += f.active ? 1 : 0;
  return n;
}

MatX resetJacobian(const FilterState& prior, const VecX& delta) {
  const StateLayout& l = prior.layout;
  MatX j = MatX::Identity(l.dim(), l.dim());
  j.block<3, 3>(L::kAtt, L::kAtt) = rightJacobian(delta.segment<3>(L::kAtt));
  j.block<3, 3>(L::kCamAtt, L::kCamAtt) = rightJacobian(delta.segment<3>(L::kCamAtt));
  if (l.has_radar) {
    j.block<3, 3>(l.radarAtt(), l.radarAtt()) = rightJacobian(delta.segment<3>(l.radarAtt()));
  }
  for (int i = 0; i < l.num_features; ++i) {
    if (!prior.features[i].active) continue;
    const Mat32 n = prior.features[i].bearing.tangentBasis();
    const int b = l.bearing(i);
    j.block<2, 2>(b, b) = n.transpose() * rightJacobian(n * delta.segment<2>(b)) * n;
  }
  return j;
}

}  // namespace rvio::estimator
