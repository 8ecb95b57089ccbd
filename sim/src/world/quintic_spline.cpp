#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <stdexcept>

#include "rvio/sim/world/trajectory.h"

namespace rvio::sim {

namespace {
// d^r/ds^r of s^n at s, i.e. n!/(n−r)! s^(n−r)
double powerDerivative(int n, int r, double s) {
  if (r > n) return 0.0;
  double factor = 1.0;
  for (int k = 0; k < r; ++k) factor *= (n - k);
  double p = 1.0;
  for (int k = 0; k < n - r; ++k) p *= s;
  return factor * p;
}
}  // namespace

// Segment i is x_i(s) = Σ_n c_{i,n} s^n with s = (t − t_i)/T_i ∈ [0, 1]; d^r x/dt^r = T_i^(−r)
// d^r x/ds^r. In s the equations depend only on ratios of the T_i, so scaling time is exact.
QuinticSpline::QuinticSpline(std::vector<double> times, const Eigen::MatrixXd& values)
    : times_(std::move(times)) {
  const int knots = static_cast<int>(times_.size());
  if (knots < 1 || values.rows() != knots) {
    throw std::invalid_argument("QuinticSpline: need one row of values per knot (at least one)");
  }
  for (int i = 1; i < knots; ++i) {
    if (!(times_[i] > times_[i - 1])) {
      throw std::invalid_argument("QuinticSpline: knot times must increase strictly");
    }
  }
  constant_ = values.row(0).transpose();
  if (knots == 1) return;
  const int M = knots - 1, N = 6 * M, D = static_cast<int>(values.cols());
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(N, D);
  int row = 0;
  auto T = [&](int i) { return times_[i + 1] - times_[i]; };
  // interpolation: x_i(0) = x_i, x_i(1) = x_{i+1}
  for (int i = 0; i < M; ++i) {
    entries.emplace_back(row, 6 * i, 1.0);
    rhs.row(row++) = values.row(i);
    for (int n = 0; n < 6; ++n) entries.emplace_back(row, 6 * i + n, 1.0);
    rhs.row(row++) = values.row(i + 1);
  }
  // derivatives 1..4 continuous at interior knots, written in units of segment i's time
  for (int i = 0; i + 1 < M; ++i) {
    for (int r = 1; r <= 4; ++r) {
      const double ratio = std::pow(T(i) / T(i + 1), r);
      for (int n = r; n < 6; ++n) entries.emplace_back(row, 6 * i + n, powerDerivative(n, r, 1.0));
      entries.emplace_back(row, 6 * (i + 1) + r, -powerDerivative(r, r, 0.0) * ratio);
      ++row;
    }
  }
  // at rest at both ends: velocity and acceleration zero
  for (int r = 1; r <= 2; ++r) {
    entries.emplace_back(row++, r, powerDerivative(r, r, 0.0));
    for (int n = r; n < 6; ++n) entries.emplace_back(row, 6 * (M - 1) + n, powerDerivative(n, r, 1.0));
    ++row;
  }
  Eigen::SparseMatrix<double> A(N, N);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throw std::invalid_argument("QuinticSpline: singular system");
  const Eigen::MatrixXd c = lu.solve(rhs);
  coeffs_.resize(M);
  for (int i = 0; i < M; ++i) coeffs_[i] = c.middleRows(6 * i, 6);
}

Eigen::VectorXd QuinticSpline::eval(double t, int order) const {
  if (coeffs_.empty() || t <= times_.front() || t >= times_.back()) {
    if (order > 0) return Eigen::VectorXd::Zero(constant_.size());
    if (coeffs_.empty() || t <= times_.front()) return constant_;
    const auto& c = coeffs_.back();
    return c.colwise().sum().transpose();  // x(s = 1)
  }
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const int i = static_cast<int>(it - times_.begin()) - 1;
  const double T = times_[i + 1] - times_[i];
  const double s = (t - times_[i]) / T;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(coeffs_[i].cols());
  for (int n = order; n < 6; ++n) out += powerDerivative(n, order, s) * coeffs_[i].row(n).transpose();
  return out / std::pow(T, order);
}

}  // namespace rvio::sim
