#include "rvio/estimator/update/iekf_update.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

namespace rvio::estimator {

const char* toString(UpdateStatus s) {
  switch (s) {
    case UpdateStatus::kAccepted: return "accepted";
    case UpdateStatus::kGated: return "gated";
    case UpdateStatus::kInvalid: return "invalid";
    case UpdateStatus::kNotConverged: return "not_converged";
    case UpdateStatus::kNumericFailure: return "numeric_failure";
    case UpdateStatus::kRejected: return "rejected";
  }
  return "unknown";
}

namespace {

/// The smallest range of columns outside which H is exactly zero.
struct ColumnSpan {
  Eigen::Index first = 0, width = 0;
};
ColumnSpan columnSpan(const MatX& H) {
  Eigen::Index first = -1, last = -1;
  for (Eigen::Index c = 0; c < H.cols(); ++c) {
    if ((H.col(c).array() != 0.0).any()) {
      if (first < 0) first = c;
      last = c;
    }
  }
  if (first < 0) return {};
  return {first, last - first + 1};
}

/// Temporaries of applyBlock, allocated once per applyReset rather than twice per block.
template <int N>
struct BlockScratch {
  Eigen::Matrix<double, N, Eigen::Dynamic> rows;
  Eigen::Matrix<double, Eigen::Dynamic, N> cols;
};

/// P ← J P Jᵀ restricted to the N rows and columns at `at` (J identity elsewhere).
template <int N>
void applyBlock(MatX& P, int at, const Eigen::Matrix<double, N, N>& j, BlockScratch<N>& t) {
  if constexpr (N == 2) {
    // in place: a two-term sum is a0 + a1 in every Eigen product kernel, so these are its bits
    for (Eigen::Index c = 0; c < P.cols(); ++c) {
      const double a = P(at, c), b = P(at + 1, c);
      P(at, c) = j(0, 0) * a + j(0, 1) * b;
      P(at + 1, c) = j(1, 0) * a + j(1, 1) * b;
    }
    for (Eigen::Index r = 0; r < P.rows(); ++r) {
      const double a = P(r, at), b = P(r, at + 1);
      P(r, at) = a * j(0, 0) + b * j(0, 1);
      P(r, at + 1) = a * j(1, 0) + b * j(1, 1);
    }
  } else {
    t.rows.noalias() = j * P.middleRows<N>(at);
    P.middleRows<N>(at) = t.rows;
    t.cols.noalias() = P.middleCols<N>(at) * j.transpose();
    P.middleCols<N>(at) = t.cols;
  }
}

}  // namespace

MatX covarianceAfterUpdate(const MatX& P, const MatX& K, const MatX& pht) {
  const Eigen::Index m = K.cols();
  if (m < 1 || m > 2) return P - K * pht.transpose();
  const Eigen::Index n = P.rows();
  MatX out(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double b0 = pht(j, 0);
    if (m == 1) {
      for (Eigen::Index i = 0; i < n; ++i) out(i, j) = P(i, j) + (0.0 + K(i, 0) * b0) * -1.0;
      continue;
    }
    const double b1 = pht(j, 1);
    for (Eigen::Index i = 0; i < n; ++i) {
      out(i, j) = P(i, j) + ((0.0 + K(i, 0) * b0) + K(i, 1) * b1) * -1.0;
    }
  }
  return out;
}

void applyReset(const FilterState& prior, const VecX& delta, MatX& P) {
  using L = StateLayout;
  const StateLayout& l = prior.layout;
  BlockScratch<3> t3;
  BlockScratch<2> t2;
  applyBlock<3>(P, L::kAtt, rightJacobian(delta.segment<3>(L::kAtt)), t3);
  applyBlock<3>(P, L::kCamAtt, rightJacobian(delta.segment<3>(L::kCamAtt)), t3);
  if (l.has_radar) {
    applyBlock<3>(P, l.radarAtt(), rightJacobian(delta.segment<3>(l.radarAtt())), t3);
  }
  for (int i = 0; i < l.num_features; ++i) {
    if (!prior.features[i].active) continue;
    const int b = l.bearing(i);
    const Mat32 n = prior.features[i].bearing.tangentBasis();
    const Eigen::Matrix2d j = n.transpose() * rightJacobian(n * delta.segment<2>(b)) * n;
    applyBlock<2>(P, b, j, t2);
  }
}

namespace {

/// The covariance after an update with the last linearisation (K = P Hᵀ S⁻¹), reset applied.
MatX updatedCovariance(const FilterState& prior, const MatX& R, bool joseph_form,
                       const MatX& pht, const MatX& H, const Eigen::LLT<MatX>& s_llt,
                       const VecX& delta) {
  const MatX& P = prior.P;
  const MatX k = s_llt.solve(pht.transpose()).transpose();
  MatX p_new;
  if (joseph_form) {
    MatX ikh = -k * H;
    ikh.diagonal().array() += 1.0;
    p_new = ikh * P * ikh.transpose() + k * R * k.transpose();
  } else {
    p_new = covarianceAfterUpdate(P, k, pht);
  }
  applyReset(prior, delta, p_new);
  return p_new;
}

}  // namespace

UpdateResult iekfUpdate(FilterState& x,
                        const MatX& R,
                        const MeasurementFunction& h,
                        const IekfOptions& options) {
  return iekfUpdate(x, x, R, h, options);
}

UpdateResult iekfUpdate(const FilterState& prior,
                        FilterState& posterior,
                        const MatX& R,
                        const MeasurementFunction& h,
                        const IekfOptions& options) {
  if (options.defer_covariance && &posterior == &prior) {
    throw std::invalid_argument(
        "iekfUpdate: defer_covariance needs a posterior apart from the prior");
  }
  UpdateResult result;
  const MatX& P = prior.P;
  // The mean only: the iterations must not copy the covariance.
  FilterState mean;
  mean.layout = prior.layout;
  mean.t_ns = prior.t_ns;
  mean.nav = prior.nav;
  mean.camera = prior.camera;
  mean.radar = prior.radar;
  mean.features = prior.features;
  VecX e_i = VecX::Zero(prior.layout.dim());
  if (options.initial_delta.size() == e_i.size()) e_i = options.initial_delta;
  const int only = options.measured_feature;
  const bool one_feature = only >= 0 && only < prior.layout.num_features;
  // The linearisation point x̂ ⊞ e_i (with one_feature: ⊞ on that slot only).
  FilterState xi = mean;
  auto relinearise = [&] {
    if (one_feature) {
      xi.features[only] = mean.features[only];
      xi.applyFeatureDelta(only, e_i);
    } else {
      xi = mean.boxPlus(e_i);
    }
  };
  relinearise();
  // the iterations' temporaries, allocated once per update
  VecX r;
  MatX H;
  MatX pht;
  MatX s;
  Eigen::LLT<MatX> s_llt;
  VecX nu, s_inv_nu, e_next;
  bool converged = false;
  const int max_it = std::max(1, options.max_iterations);
  for (int it = 0; it < max_it; ++it) {
    result.iterations = it + 1;
    if (!h(xi, r, H)) {
      result.status = UpdateStatus::kInvalid;
      return result;
    }
    if (!r.allFinite() || !H.allFinite()) {
      result.status = UpdateStatus::kNumericFailure;
      return result;
    }
    // H is often zero outside a few columns (a photometric row sees only its feature's bearing):
    // P Hᵀ then only needs those columns of P, and H P Hᵀ only those rows of P Hᵀ.
    const ColumnSpan span = columnSpan(H);
    if (span.width == 0) {
      pht.setZero(P.rows(), H.rows());
    } else {
      pht.noalias() =
          P.middleCols(span.first, span.width) * H.middleCols(span.first, span.width).transpose();
    }
    s = R;
    if (span.width > 0) {
      s.noalias() += H.middleCols(span.first, span.width) * pht.middleRows(span.first, span.width);
    }
    s_llt.compute(s);
    // a NaN passes Eigen's LLT and then any χ² gate (NaN > threshold is false): refused here
    if (!s.allFinite() || s_llt.info() != Eigen::Success) {
      result.status = UpdateStatus::kNumericFailure;
      return result;
    }
    if (span.width > 0) {
      nu = r - H.middleCols(span.first, span.width) * e_i.segment(span.first, span.width);
    } else {
      nu = r;
    }
    s_inv_nu = s_llt.solve(nu);
    result.mahalanobis2 = nu.dot(s_inv_nu);
    if (!std::isfinite(result.mahalanobis2)) {
      result.status = UpdateStatus::kNumericFailure;
      return result;
    }
    e_next.noalias() = -pht * s_inv_nu;
    const double step = (e_next - e_i).norm();
    e_i.swap(e_next);
    relinearise();
    if (step < options.stop_norm) {
      converged = true;
      break;
    }
  }
  if (options.chi2_threshold > 0.0 && result.mahalanobis2 > options.chi2_threshold) {
    result.status = UpdateStatus::kGated;
    return result;
  }
  if (!converged && options.reject_unconverged && max_it > 1) {
    result.status = UpdateStatus::kNotConverged;
    return result;
  }
  if (!e_i.allFinite()) {
    result.status = UpdateStatus::kNumericFailure;
    return result;
  }
  if (one_feature) xi = mean.boxPlus(e_i);
  if (options.accept && !options.accept(xi)) {
    result.status = UpdateStatus::kRejected;
    return result;
  }
  result.delta = e_i;
  result.status = UpdateStatus::kAccepted;
  if (options.defer_covariance) {
    result.pending.pht = std::move(pht);
    result.pending.H = std::move(H);
    result.pending.s_llt = std::move(s_llt);
    posterior = std::move(xi);
    return result;
  }
  xi.P = updatedCovariance(prior, R, options.joseph_form, pht, H, s_llt, e_i);
  xi.symmetrize();
  posterior = std::move(xi);  // last: `posterior` may be `prior`
  return result;
}

void finishCovariance(const FilterState& prior, const MatX& R, const UpdateResult& accepted,
                      const IekfOptions& options, FilterState& posterior) {
  const PendingCovariance& c = accepted.pending;
  posterior.P = updatedCovariance(prior, R, options.joseph_form, c.pht, c.H, c.s_llt,
                                  accepted.delta);
  posterior.symmetrize();
}

}  // namespace rvio::estimator
