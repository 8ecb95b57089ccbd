// Random filter states for the Jacobian tests (seeded).
#pragma once

#include <random>

#include "rvio/estimator/state/filter_state.h"

namespace rvio::test {

inline estimator::FilterState randomState(int features, bool radar, unsigned seed) {
  using namespace estimator;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  auto v3 = [&](double s) { return Vec3(s * n(rng), s * n(rng), s * n(rng)); };
  FilterState x(StateLayout(features, radar));
  x.nav.p_IB_I = v3(3.0);
  x.nav.v_B = v3(2.0);
  x.nav.q_IB = expQuat(v3(1.0));
  x.nav.acc_bias = v3(0.1);
  x.nav.gyr_bias = v3(0.02);
  x.camera.q_BS = expQuat(v3(1.0));
  x.camera.p_BS_B = v3(0.1);
  x.radar.q_BS = expQuat(v3(1.0));
  x.radar.p_BS_B = v3(0.1);
  for (int i = 0; i < features; ++i) {
    FeatureState& f = x.features[i];
    f.active = (i % 4) != 3;  // leave some slots empty
    f.bearing = Bearing::fromVector(Vec3(0.4 * n(rng), 0.4 * n(rng), 1.0));
    f.inv_distance = 0.1 + 0.4 * std::abs(n(rng));
  }
  const int dim = x.layout.dim();
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(dim, dim) * 0.1;
  x.P = a * a.transpose() + 1e-3 * Eigen::MatrixXd::Identity(dim, dim);
  for (int i = 0; i < features; ++i) {
    if (!x.features[i].active) x.resetFeatureCovariance(i, 0.0, 0.0);
  }
  return x;
}

}  // namespace rvio::test
