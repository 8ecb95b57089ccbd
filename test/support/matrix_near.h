// Entry-wise matrix comparison for the tests, with a failure message that names the check and its
// worst entry:
//   EXPECT_MATRIX_NEAR("P after the update", x.P, generic.P, 1e-9);
// and the tolerance of results that may differ only in the order of their floating-point sums.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace rvio::test {

/// "(x, y, z)": a vector (or matrix, column by column) for the name of a check.
inline std::string str(const Eigen::MatrixXd& v) {
  std::ostringstream out;
  out << "(";
  for (Eigen::Index k = 0; k < v.size(); ++k) out << (k ? ", " : "") << v(k);
  out << ")";
  return out.str();
}

/// Passes when every |actual(r, c) − expected(r, c)| ≤ tol (non-finite entries pass only when
/// equal). The failure names the check, the worst entry (row, col) with both values, the tolerance
/// and how many entries exceed it; small matrices are printed whole. `actual_is` and `expected_is`
/// name the two sides in the message ("analytic", "numeric").
inline ::testing::AssertionResult matrixNear(const std::string& name,
                                             const Eigen::MatrixXd& actual,
                                             const Eigen::MatrixXd& expected,
                                             double tol,
                                             const char* actual_is = "actual",
                                             const char* expected_is = "expected") {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure()
           << name << ": " << actual_is << " is " << actual.rows() << " x " << actual.cols() << ", "
           << expected_is << " is " << expected.rows() << " x " << expected.cols();
  }
  double worst = 0.0;
  Eigen::Index worst_r = 0, worst_c = 0, above = 0;
  for (Eigen::Index c = 0; c < actual.cols(); ++c) {
    for (Eigen::Index r = 0; r < actual.rows(); ++r) {
      const double a = actual(r, c), e = expected(r, c);
      double diff = a == e ? 0.0 : std::abs(a - e);
      if (std::isnan(diff)) diff = std::numeric_limits<double>::infinity();
      if (diff > tol) ++above;
      if (diff > worst) worst = diff, worst_r = r, worst_c = c;
    }
  }
  if (above == 0) return ::testing::AssertionSuccess();
  std::ostringstream what;
  what.precision(std::numeric_limits<double>::max_digits10);
  what << name << ": worst entry (" << worst_r << ", " << worst_c << "): " << actual_is << " "
       << actual(worst_r, worst_c) << " vs " << expected_is << " " << expected(worst_r, worst_c)
       << std::setprecision(3) << ", difference " << worst << " > tolerance " << tol << " ("
       << above << " of " << actual.size() << " entries above it)";
  ::testing::AssertionResult failure = ::testing::AssertionFailure() << what.str();
  if (actual.size() <= 36) {
    failure << "\n" << actual_is << ":\n" << actual << "\n" << expected_is << ":\n" << expected;
  }
  return failure;
}

/// The tolerance for two results that may differ only in the order of their floating-point sums
/// (another kernel, blocking or vectorisation of the same products): a sum of `terms` terms
/// carries a rounding error of at most about terms·ε times the sum of their magnitudes, so two
/// orders of it differ by at most twice that. `magnitude` bounds that sum of magnitudes; `ulps`
/// (default 4) covers the factor 2 and the products' own rounding.
inline double reorderingTolerance(int terms, double magnitude, double ulps = 4.0) {
  return ulps * terms * std::numeric_limits<double>::epsilon() * magnitude;
}

}  // namespace rvio::test

/// EXPECT_MATRIX_NEAR(name, actual, expected, tol): see rvio::test::matrixNear.
#define EXPECT_MATRIX_NEAR(name, actual, expected, tol) \
  EXPECT_TRUE(::rvio::test::matrixNear(name, actual, expected, tol))
#define ASSERT_MATRIX_NEAR(name, actual, expected, tol) \
  ASSERT_TRUE(::rvio::test::matrixNear(name, actual, expected, tol))
