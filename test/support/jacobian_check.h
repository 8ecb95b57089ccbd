// The numerical check of an analytic Jacobian, one line per check:
//   EXPECT_JACOBIAN_NEAR("projection at p", J, project, p, 1e-5);
//   EXPECT_MANIFOLD_JACOBIAN_NEAR("bearing projection", J, project, mu, boxPlus, 1e-4);
// The numeric Jacobian is the central difference of f about x0, column k perturbing x0 by ±h along
// the k-th tangent direction: with the vector's + for EXPECT_JACOBIAN_NEAR, with a retraction
// `boxplus(x, d)` (a manifold's ⊞) for EXPECT_MANIFOLD_JACOBIAN_NEAR. J's columns give the number
// of directions, its rows the size of f's value; f returns a vector (or a double). A value on a
// manifold is compared through its ⊟ inside f: f(x) = g(x) ⊟ g(x0). A last, optional argument is
// the step h (default kJacobianStep). A failure names the check, the worst entry (row, col),
// analytic against numeric and the tolerance (matrix_near.h).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>

#include "support/matrix_near.h"

namespace rvio::test {

/// The default step: for a smooth f of unit scale the truncation error (h²) and the rounding
/// error (ε/h) of a central difference are both below 1e-8 here.
constexpr double kJacobianStep = 1e-6;

namespace detail {
inline Eigen::VectorXd asVector(double v) { return Eigen::VectorXd::Constant(1, v); }
template <class Derived>
Eigen::VectorXd asVector(const Eigen::MatrixBase<Derived>& v) {
  return v;
}
}  // namespace detail

/// J(:, k) = (f(x0 ⊞ h e_k) − f(x0 ⊞ −h e_k)) / 2h for k < `directions`, ⊞ being `boxplus(x, d)`.
template <class F, class X, class BoxPlus>
Eigen::MatrixXd centralDifferences(
    F&& f, const X& x0, BoxPlus&& boxplus, int directions, double h = kJacobianStep) {
  Eigen::MatrixXd j;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(directions);
  for (int k = 0; k < directions; ++k) {
    d(k) = h;
    const Eigen::VectorXd plus = detail::asVector(f(boxplus(x0, d)));
    d(k) = -h;
    const Eigen::VectorXd minus = detail::asVector(f(boxplus(x0, d)));
    d(k) = 0.0;
    if (k == 0) j.resize(plus.size(), directions);
    // entry by entry: GCC 12 warns (-Warray-bounds, a false positive) on Eigen's packet loads
    // of the one-entry vectors of a scalar f once inlined here
    for (Eigen::Index r = 0; r < plus.size(); ++r) j(r, k) = (plus(r) - minus(r)) / (2.0 * h);
  }
  return j;
}

/// The same about a vector x0, ⊞ being its +.
template <class F, class Derived>
Eigen::MatrixXd centralDifferences(F&& f,
                                   const Eigen::MatrixBase<Derived>& x0,
                                   double h = kJacobianStep) {
  using Vector = typename Derived::PlainObject;
  const Vector x = x0;
  return centralDifferences(
      std::forward<F>(f),
      x,
      [](const Vector& v, const Eigen::VectorXd& d) -> Vector { return v + d; },
      static_cast<int>(x.size()),
      h);
}

/// Every entry of the analytic J within `tol` of the central differences of f about the vector x0.
template <class F, class Derived>
::testing::AssertionResult jacobianNear(const std::string& name,
                                        const Eigen::MatrixXd& analytic,
                                        F&& f,
                                        const Eigen::MatrixBase<Derived>& x0,
                                        double tol,
                                        double h = kJacobianStep) {
  return matrixNear(
      name, analytic, centralDifferences(std::forward<F>(f), x0, h), tol, "analytic", "numeric");
}

/// The same about x0 on a manifold, perturbed through `boxplus(x, d)` along J's columns.
template <class F, class X, class BoxPlus>
::testing::AssertionResult manifoldJacobianNear(const std::string& name,
                                                const Eigen::MatrixXd& analytic,
                                                F&& f,
                                                const X& x0,
                                                BoxPlus&& boxplus,
                                                double tol,
                                                double h = kJacobianStep) {
  const Eigen::MatrixXd numeric = centralDifferences(
      std::forward<F>(f), x0, std::forward<BoxPlus>(boxplus), static_cast<int>(analytic.cols()), h);
  return matrixNear(name, analytic, numeric, tol, "analytic", "numeric");
}

}  // namespace rvio::test

/// EXPECT_JACOBIAN_NEAR(name, J, f, x0, tol[, h]): see rvio::test::jacobianNear.
#define EXPECT_JACOBIAN_NEAR(name, J, ...) \
  EXPECT_TRUE(::rvio::test::jacobianNear(name, J, __VA_ARGS__))
#define ASSERT_JACOBIAN_NEAR(name, J, ...) \
  ASSERT_TRUE(::rvio::test::jacobianNear(name, J, __VA_ARGS__))
/// EXPECT_MANIFOLD_JACOBIAN_NEAR(name, J, f, x0, boxplus, tol[, h]): see
/// rvio::test::manifoldJacobianNear.
#define EXPECT_MANIFOLD_JACOBIAN_NEAR(name, J, ...) \
  EXPECT_TRUE(::rvio::test::manifoldJacobianNear(name, J, __VA_ARGS__))
#define ASSERT_MANIFOLD_JACOBIAN_NEAR(name, J, ...) \
  ASSERT_TRUE(::rvio::test::manifoldJacobianNear(name, J, __VA_ARGS__))
