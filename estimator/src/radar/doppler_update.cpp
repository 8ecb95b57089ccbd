#include "rvio/estimator/radar/doppler_update.h"

#include <cmath>

#include "rvio/estimator/math/so3.h"
#include "rvio/estimator/update/iekf_update.h"

namespace rvio::estimator::radar {
namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Row12 = Eigen::Matrix<double, 1, 12>;

// The error-state entries h depends on: δv_B, δb_g, δp_BR_B, δθ_BR (the last two may be absent).
struct SparseRows {
  int offset[4];
  int blocks;  // 2 without, 4 with the radar block
};

SparseRows sparseRowsOf(const StateLayout& l) {
  if (l.has_radar)
    return {{StateLayout::kVel, StateLayout::kGyrBias, l.radarPos(), l.radarAtt()}, 4};
  return {{StateLayout::kVel, StateLayout::kGyrBias, -1, -1}, 2};
}

DopplerModelInput modelInput(const FilterState& x,
                             const SensorExtrinsics& fixed_radar,
                             const Eigen::Vector3d& omega_bar_B) {
  const SensorExtrinsics& radar = x.layout.has_radar ? x.radar : fixed_radar;
  return {x.nav.v_B, x.nav.gyr_bias, omega_bar_B, radar.p_BS_B, radar.q_BS};
}

// h at x̂ ⊞ e restricted to the sparse entries, and its Jacobian there.
double residualAt(DopplerModelInput in,
                  const Vec12& e,
                  int blocks,
                  const Eigen::Vector3d& mu,
                  double v_r,
                  Row12& h) {
  in.v_B += e.segment<3>(0);
  in.b_g += e.segment<3>(3);
  if (blocks == 4) {
    in.p_BR_B += e.segment<3>(6);
    in.q_BR = in.q_BR * expQuat(e.segment<3>(9));
  }
  DopplerJacobians J;
  const double r = predictRadialSpeed(mu, in, &J) - v_r;
  h << J.d_v_B, J.d_b_g, J.d_p_BR_B, J.d_theta_BR;
  if (blocks == 2) h.tail<6>().setZero();
  return r;
}

// Applies the correction of the entries h depends on (the next point is linearised there).
void applySparse(FilterState& x, const SparseRows& rows, const Eigen::VectorXd& e) {
  x.nav.v_B += e.segment<3>(StateLayout::kVel);
  x.nav.gyr_bias += e.segment<3>(StateLayout::kGyrBias);
  if (rows.blocks == 4) {
    x.radar.p_BS_B += e.segment<3>(rows.offset[2]);
    x.radar.q_BS = (x.radar.q_BS * expQuat(e.segment<3>(rows.offset[3]))).normalized();
  }
}

// Gathers the covariance of the sparse entries.
Eigen::Matrix<double, 12, 12> sparseCovariance(const Eigen::MatrixXd& P, const SparseRows& rows) {
  Eigen::Matrix<double, 12, 12> c = Eigen::Matrix<double, 12, 12>::Zero();
  for (int a = 0; a < rows.blocks; ++a) {
    for (int b = 0; b < rows.blocks; ++b) {
      c.block<3, 3>(3 * a, 3 * b) = P.block<3, 3>(rows.offset[a], rows.offset[b]);
    }
  }
  return c;
}

// The aliasing guard of the header: can the state's radar speed be beyond the Doppler limit?
bool mayBeAliased(const FilterState& x,
                  const DopplerModelInput& prior,
                  const DopplerUpdateConfig& c) {
  if (c.max_unambiguous_speed_mps <= 0.0) return false;
  const Eigen::Vector3d v_R = radarVelocity(prior);
  const double speed = v_R.norm();
  if (!(speed > 0.0)) return !std::isfinite(speed);
  const Eigen::Vector3d u_B = prior.q_BR * (v_R / speed);
  const double sigma =
      std::sqrt(u_B.dot(x.P.block<3, 3>(StateLayout::kVel, StateLayout::kVel) * u_B));
  return !(speed + std::sqrt(c.chi2_gate) * sigma <= c.max_unambiguous_speed_mps);
}

// The lock-out test of the header: which points to fuse without the gate (empty: none).
std::vector<bool> lockoutRecovery(const FilterState& x,
                                  const RadarScan& scan,
                                  const Eigen::Vector3d& omega_bar_B,
                                  const SensorExtrinsics& fixed_radar,
                                  const DopplerUpdateConfig& config) {
  if (!config.gate_recovery || config.chi2_gate <= 0.0) return {};
  const SparseRows rows = sparseRowsOf(x.layout);
  const Eigen::Matrix<double, 12, 12> c = sparseCovariance(x.P, rows);
  const DopplerModelInput prior = modelInput(x, fixed_radar, omega_bar_B);
  if (mayBeAliased(x, prior, config)) return {};
  const Eigen::Vector3d v_R = radarVelocity(prior);
  int valid = 0, gated = 0;
  for (const RadarPoint& point : scan.points) {
    if (!config.filter.accepts(point)) continue;
    Row12 h;
    const Eigen::Vector3d mu = point.p_R.normalized();
    const double r = residualAt(prior, Vec12::Zero(), rows.blocks, mu, point.v_r, h);
    const double noise = pointNoiseVariance(config, mu, point.snr_db, v_R);
    ++valid;
    gated += r * r / (h * c * h.transpose() + noise) > config.chi2_gate;
  }
  const double share = config.recovery_gated_share;
  if (valid < config.recovery_min_points || gated <= share * valid) return {};
  const EgoVelocityEstimate ego = estimateEgoVelocity(scan, config.recovery_ego_velocity);
  if (ego.status != EgoVelocityStatus::kOk) return {};
  if (static_cast<double>(ego.inliers.size()) <= share * valid) return {};
  std::vector<bool> ungated(scan.points.size(), false);
  for (int i : ego.inliers) ungated[static_cast<size_t>(i)] = true;
  return ungated;
}

}  // namespace

double bearingNoiseVariance(const DopplerUpdateConfig& config, double snr_db) {
  if (!(config.angular_resolution_deg > 0.0)) return 0.0;
  const double s = std::sin(config.angular_resolution_deg * M_PI / 180.0);
  return s * s / (2.0 * std::pow(10.0, snr_db / 10.0));
}

double pointNoiseVariance(const DopplerUpdateConfig& config,
                          const Eigen::Vector3d& mu_R,
                          double snr_db,
                          const Eigen::Vector3d& v_R) {
  const double sigma2 = bearingNoiseVariance(config, snr_db);
  if (sigma2 == 0.0) return config.noise_variance;
  return config.noise_variance + sigma2 * (v_R - mu_R.dot(v_R) * mu_R).squaredNorm();
}

double dopplerResidual(const FilterState& x,
                       const SensorExtrinsics& fixed_radar,
                       const Eigen::Vector3d& mu_R,
                       double v_r,
                       const Eigen::Vector3d& omega_bar_B,
                       Eigen::RowVectorXd* H) {
  const SparseRows rows = sparseRowsOf(x.layout);
  Row12 h;
  const double r =
      residualAt(modelInput(x, fixed_radar, omega_bar_B), Vec12::Zero(), rows.blocks, mu_R, v_r, h);
  if (H != nullptr) {
    H->setZero(x.layout.dim());
    for (int b = 0; b < rows.blocks; ++b) H->segment<3>(rows.offset[b]) = h.segment<3>(3 * b);
  }
  return r;
}

DopplerScanStats updateDopplerScan(FilterState& x,
                                   const RadarScan& scan,
                                   const Eigen::Vector3d& omega_bar_B,
                                   const SensorExtrinsics& fixed_radar,
                                   const DopplerUpdateConfig& config,
                                   bool hold_extrinsics) {
  DopplerScanStats stats;
  stats.points = static_cast<int>(scan.points.size());
  const SparseRows rows = sparseRowsOf(x.layout);
  const int n = 3 * rows.blocks;
  const Eigen::Index dim = x.layout.dim();
  Eigen::MatrixXd& P = x.P;
  Eigen::VectorXd pht(dim), e_full(dim);
  Eigen::VectorXd e_scan = Eigen::VectorXd::Zero(dim);  // summed correction, for the reset
  const std::vector<bool> ungated = lockoutRecovery(x, scan, omega_bar_B, fixed_radar, config);
  stats.gate_recovered = !ungated.empty();
  stats.extrinsics_held = hold_extrinsics && rows.blocks == 4;
  Eigen::VectorXd pht_held;  // pht with the extrinsic rows zeroed, when held

  for (size_t k = 0; k < scan.points.size(); ++k) {
    const RadarPoint& point = scan.points[k];
    if (!config.filter.accepts(point)) {
      ++stats.filtered;
      continue;
    }
    const Eigen::Vector3d mu = point.p_R.normalized();
    const DopplerModelInput prior = modelInput(x, fixed_radar, omega_bar_B);
    const double noise = pointNoiseVariance(config, mu, point.snr_db, radarVelocity(prior));

    // iterate on the 12 entries h depends on; pht = P Hᵀ is re-gathered per linearisation
    const bool gate = config.chi2_gate > 0.0 && (ungated.empty() || !ungated[k]);
    Vec12 e = Vec12::Zero();
    Row12 h;
    double s = 0.0, nu = 0.0;
    bool ok = true;
    for (int it = 0; it < std::max(1, config.max_iterations); ++it) {
      const double r = residualAt(prior, e, rows.blocks, mu, point.v_r, h);
      // held extrinsics: h is taken at their estimate, as if they were known
      const int h_blocks = stats.extrinsics_held ? 2 : rows.blocks;
      if (stats.extrinsics_held) h.tail<6>().setZero();
      pht.noalias() = P.middleCols<3>(rows.offset[0]) * h.segment<3>(0).transpose();
      for (int b = 1; b < h_blocks; ++b) {
        pht.noalias() += P.middleCols<3>(rows.offset[b]) * h.segment<3>(3 * b).transpose();
      }
      Vec12 pht_sparse = Vec12::Zero();
      for (int b = 0; b < rows.blocks; ++b)
        pht_sparse.segment<3>(3 * b) = pht.segment<3>(rows.offset[b]);
      s = h.head(n).dot(pht_sparse.head(n)) + noise;
      nu = r - h.head(n).dot(e.head(n));
      if (!std::isfinite(s) || !std::isfinite(nu) || !(s > 0.0)) {
        ok = false;
        break;
      }
      Vec12 gain_sparse = pht_sparse;
      if (stats.extrinsics_held) gain_sparse.tail<6>().setZero();
      const Vec12 e_next = -gain_sparse * (nu / s);
      const double step = (e_next - e).norm();
      e = e_next;
      if (step < config.stop_norm) break;
    }
    if (!ok) {
      ++stats.failed;
      continue;
    }
    if (gate && nu * nu / s > config.chi2_gate) {
      ++stats.gated;
      continue;
    }
    // accept: the full correction, the mean, and P ← P − pht phtᵀ / s
    if (stats.extrinsics_held) {
      // Schmidt update (header): P − (k̃ kᵀ + k k̃ᵀ − k̃ k̃ᵀ) / s
      pht_held = pht;
      pht_held.segment<3>(rows.offset[2]).setZero();
      pht_held.segment<3>(rows.offset[3]).setZero();
      e_full = -pht_held * (nu / s);
      applySparse(x, rows, e_full);
      P.noalias() -= pht_held * (pht.transpose() / s);
      // k − k̃ is non-zero on the extrinsic rows only: the second term touches those 6 rows
      for (int b = 2; b < 4; ++b) {
        const int r0 = rows.offset[b];
        P.middleRows<3>(r0).noalias() -= pht.segment<3>(r0) * (pht_held.transpose() / s);
      }
    } else {
      e_full = -pht * (nu / s);
      applySparse(x, rows, e_full);
      P.noalias() -= pht * (pht.transpose() / s);
    }
    e_scan += e_full;
    ++stats.accepted;
    stats.inliers.push_back(static_cast<int>(k));
  }
  if (stats.accepted > 0) {
    // the entries h does not depend on get the summed correction once (see the header)
    Eigen::VectorXd rest = e_scan;
    for (int b = 0; b < rows.blocks; ++b) rest.segment<3>(rows.offset[b]).setZero();
    x.applyDelta(rest);
    applyReset(x, e_scan, P);
    x.symmetrize();
  }
  return stats;
}

}  // namespace rvio::estimator::radar
