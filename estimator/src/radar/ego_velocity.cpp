#include "rvio/estimator/radar/ego_velocity.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace rvio::estimator::radar {
namespace {

// SplitMix64 step: a small, portable generator so that RANSAC draws are identical everywhere.
uint64_t nextRandom(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

struct LinearSystem {
  Eigen::MatrixX3d H;      ///< rows mu_i^T
  Eigen::VectorXd y;       ///< -v_r,i
  std::vector<int> index;  ///< point index in the scan
};

LinearSystem rowsOf(const LinearSystem& all, const std::vector<int>& rows) {
  LinearSystem out;
  out.H.resize(static_cast<Eigen::Index>(rows.size()), 3);
  out.y.resize(static_cast<Eigen::Index>(rows.size()));
  for (size_t k = 0; k < rows.size(); ++k) {
    out.H.row(static_cast<Eigen::Index>(k)) = all.H.row(rows[k]);
    out.y(static_cast<Eigen::Index>(k)) = all.y(rows[k]);
    out.index.push_back(all.index[static_cast<size_t>(rows[k])]);
  }
  return out;
}

std::vector<int> inliersOf(const LinearSystem& sys, const Eigen::Vector3d& v, double threshold) {
  const Eigen::VectorXd residual = sys.H * v - sys.y;
  std::vector<int> inliers;
  for (Eigen::Index i = 0; i < residual.size(); ++i) {
    if (std::abs(residual(i)) < threshold) inliers.push_back(static_cast<int>(i));
  }
  return inliers;
}

// RANSAC over exact 3-point solutions; returns the largest inlier set (rows of `sys`).
std::vector<int> ransac(const LinearSystem& sys, const EgoVelocityConfig& config, uint64_t seed) {
  const int n = static_cast<int>(sys.y.size());
  uint64_t state = seed;
  std::vector<int> best;
  for (int it = 0; it < config.ransacIterations(); ++it) {
    int pick[3];
    for (int k = 0; k < 3; ++k) {
      bool fresh = false;
      while (!fresh) {
        pick[k] = static_cast<int>(nextRandom(state) % static_cast<uint64_t>(n));
        fresh = std::find(pick, pick + k, pick[k]) == pick + k;
      }
    }
    Eigen::Matrix3d A;
    Eigen::Vector3d b;
    for (int k = 0; k < 3; ++k) {
      A.row(k) = sys.H.row(pick[k]);
      b(k) = sys.y(pick[k]);
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
    if (lu.rank() < 3) continue;
    std::vector<int> inliers = inliersOf(sys, lu.solve(b), config.inlier_threshold_mps);
    if (inliers.size() > best.size()) best = std::move(inliers);
  }
  return best;
}

double conditionNumber(const Eigen::Matrix3d& HtH) {
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(HtH).eigenvalues();
  return ev(0) > 0.0 ? ev(2) / ev(0) : INFINITY;
}

// ODR by Gauss-Newton on r_i = (y_i - mu_i^T v) / sqrt(s_i(v)) (see the header).
void refineOdr(const LinearSystem& sys,
               const EgoVelocityConfig& config,
               Eigen::Vector3d& v,
               Eigen::Matrix3d& P) {
  const Eigen::Index n = sys.y.size();
  Eigen::MatrixX3d var_x(n, 3);  // per-component bearing variances
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double s = config.odr_sigma_bearing_base_rad +
                       config.odr_sigma_bearing_scale_rad * (1.0 - std::abs(sys.H(i, j)));
      var_x(i, j) = s * s;
    }
  }
  const double var_y = config.odr_sigma_v_r_mps * config.odr_sigma_v_r_mps;
  Eigen::MatrixX3d J(n, 3);
  Eigen::VectorXd r(n);
  auto linearise = [&](const Eigen::Vector3d& x) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double e = sys.y(i) - sys.H.row(i).dot(x);
      const Eigen::RowVector3d ds = 2.0 * x.transpose().cwiseProduct(var_x.row(i));
      const double s = var_y + ds.dot(x.transpose()) * 0.5;
      const double sq = std::sqrt(s);
      r(i) = e / sq;
      J.row(i) = -sys.H.row(i) / sq - 0.5 * e / (s * sq) * ds;
    }
  };
  for (int it = 0; it < config.odr_max_iterations; ++it) {
    linearise(v);
    const Eigen::Vector3d step = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
    v += step;
    if (step.norm() < 1e-9) break;
  }
  linearise(v);
  const double residual_variance = r.squaredNorm() / static_cast<double>(n - 3);
  P = residual_variance * (J.transpose() * J).inverse();
}

}  // namespace

int EgoVelocityConfig::ransacIterations() const {
  const double inlier_triplet = std::pow(1.0 - outlier_probability, 3);
  return static_cast<int>(std::log(1.0 - success_probability) / std::log(1.0 - inlier_triplet));
}

std::string toString(EgoVelocityStatus status) {
  switch (status) {
    case EgoVelocityStatus::kOk:
      return "ok";
    case EgoVelocityStatus::kZeroVelocity:
      return "zero_velocity";
    case EgoVelocityStatus::kTooFewPoints:
      return "too_few_points";
    case EgoVelocityStatus::kIllConditioned:
      return "ill_conditioned";
    case EgoVelocityStatus::kSigmaTooLarge:
      return "sigma_too_large";
  }
  return "unknown";
}

EgoVelocityEstimate estimateEgoVelocity(const RadarScan& scan, const EgoVelocityConfig& config) {
  EgoVelocityEstimate out;
  // valid points -> rows mu^T v = -v_r
  LinearSystem all;
  std::vector<Eigen::Vector3d> mus;
  std::vector<double> ys;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const RadarPoint& p = scan.points[i];
    if (!config.filter.accepts(p)) continue;
    mus.push_back(p.p_R.normalized());
    ys.push_back(-p.v_r);
    all.index.push_back(static_cast<int>(i));
  }
  const Eigen::Index n = static_cast<Eigen::Index>(ys.size());
  out.valid_points = static_cast<int>(n);
  if (n < 3) return out;
  all.H.resize(n, 3);
  all.y.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    all.H.row(i) = mus[static_cast<size_t>(i)].transpose();
    all.y(i) = ys[static_cast<size_t>(i)];
  }

  // zero-velocity test on the (1 - outlier share) quantile of |v_r|
  std::vector<double> abs_vr(ys.size());
  std::transform(ys.begin(), ys.end(), abs_vr.begin(), [](double y) { return std::abs(y); });
  std::sort(abs_vr.begin(), abs_vr.end());
  const size_t q =
      std::min(abs_vr.size() - 1,
               static_cast<size_t>(static_cast<double>(n) * (1.0 - config.allowed_outlier_share)));
  if (abs_vr[q] < config.zero_velocity_threshold_mps) {
    out.status = EgoVelocityStatus::kZeroVelocity;
    out.P_R = Eigen::Matrix3d::Identity() * config.zero_velocity_sigma_mps *
              config.zero_velocity_sigma_mps;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (std::abs(all.y(i)) < config.zero_velocity_threshold_mps) {
        out.inliers.push_back(all.index[static_cast<size_t>(i)]);
      }
    }
    return out;
  }

  // RANSAC, then least squares on the inliers
  const uint64_t seed = config.seed ^ (static_cast<uint64_t>(scan.t_ns) * 0x9E3779B97F4A7C15ull);
  const LinearSystem inl = rowsOf(all, ransac(all, config, seed));
  out.inliers = inl.index;
  const Eigen::Index m = inl.y.size();
  if (m < 4) return out;  // n - 3 = 0 leaves the residual variance undefined
  const Eigen::Matrix3d HtH = inl.H.transpose() * inl.H;
  out.condition_number = conditionNumber(HtH);
  if (!(out.condition_number < config.max_condition_number)) {
    out.status = EgoVelocityStatus::kIllConditioned;
    return out;
  }
  Eigen::Vector3d v = HtH.ldlt().solve(inl.H.transpose() * inl.y);
  const Eigen::VectorXd e = inl.H * v - inl.y;
  Eigen::Matrix3d P = e.squaredNorm() / static_cast<double>(m - 3) * HtH.inverse();

  if (config.use_odr && m > config.odr_min_inliers && v.norm() > config.odr_min_speed_mps) {
    refineOdr(inl, config, v, P);
    out.odr_used = true;
  }
  P.diagonal() += config.sigma_offset_mps.cwiseProduct(config.sigma_offset_mps);
  out.v_R = v;
  out.P_R = P;
  const bool sigma_ok = (P.diagonal().array().sqrt() < config.max_sigma_mps.array()).all();
  out.status =
      sigma_ok && v.allFinite() ? EgoVelocityStatus::kOk : EgoVelocityStatus::kSigmaTooLarge;
  return out;
}

BodyVelocity bodyVelocityFromRadar(const Eigen::Vector3d& v_R,
                                   const Eigen::Matrix3d& P_R,
                                   const Eigen::Quaterniond& q_BR,
                                   const Eigen::Vector3d& p_BR_B,
                                   const Eigen::Vector3d& omega_B) {
  const Eigen::Matrix3d R_BR = q_BR.toRotationMatrix();
  BodyVelocity out;
  out.v_B = R_BR * v_R - omega_B.cross(p_BR_B);
  out.P_B = R_BR * P_R * R_BR.transpose();
  return out;
}

}  // namespace rvio::estimator::radar
