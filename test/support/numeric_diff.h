// Central-difference Jacobians for the numerical-Jacobian tests.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace rvio::test {

/// J(:, k) = (f(e_k h) − f(−e_k h)) / 2h for a function of an n-vector perturbation.
inline Eigen::MatrixXd numericJacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                       int n, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(Eigen::VectorXd::Zero(n));
  Eigen::MatrixXd j(f0.size(), n);
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    d(k) = h;
    const Eigen::VectorXd fp = f(d);
    d(k) = -h;
    const Eigen::VectorXd fm = f(d);
    j.col(k) = (fp - fm) / (2.0 * h);
  }
  return j;
}

/// Largest absolute entry of a − b.
inline double maxAbsDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace rvio::test
