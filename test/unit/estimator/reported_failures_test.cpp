// Failures users of other filter-based estimators report (the calibration ones are in
// docs/datasets.md), as regression tests of the generic IEKF update
// (estimator/src/update/iekf_update.cpp): a NaN in the χ² test (OpenVINS #310: NaN passed the
// gate, then a crash) and a covariance that is not positive definite after outliers passed the
// gate (OpenVINS #162, #324, #365). Each must end in a counted rejection (an UpdateStatus other
// than kAccepted) with the state untouched, or in an accepted update that keeps the covariance
// symmetric positive semi-definite: never a NaN state.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Eigenvalues>
#include <limits>

#include "rvio/estimator/update/iekf_update.h"
#include "support/filter_fixtures.h"

using namespace rvio::estimator;
using rvio::test::randomState;

namespace {

// z = A·p (the first two position coordinates), residual A·p − z.
auto positionMeasurement(const Vec2& z) {
  return [z](const FilterState& s, VecX& r, MatX& H) {
    r = s.nav.p_IB_I.head<2>() - z;
    H = MatX::Zero(2, s.layout.dim());
    H(0, 0) = 1;
    H(1, 1) = 1;
    return true;
  };
}

void expectUntouched(const FilterState& x, const FilterState& before) {
  EXPECT_EQ(x.boxMinus(before).norm(), 0.0);
  const auto same = (x.P.array() == before.P.array()) ||
                    (x.P.array().isNaN() && before.P.array().isNaN());
  EXPECT_TRUE(same.all());
}

double smallestEigenvalue(const MatX& P) {
  const MatX symmetric = 0.5 * (P + P.transpose());
  return Eigen::SelfAdjointEigenSolver<MatX>(symmetric).eigenvalues().minCoeff();
}

}  // namespace

TEST(ReportedFailures, NanInTheCovarianceIsANumericFailureNotAPassedGate) {
  FilterState x = randomState(0, false, 3);
  x.P(0, 0) = std::numeric_limits<double>::quiet_NaN();  // the χ² value becomes NaN
  const FilterState before = x;
  const UpdateResult r = iekfUpdate(x, 0.01 * MatX::Identity(2, 2),
                                    positionMeasurement(x.nav.p_IB_I.head<2>()), {});
  EXPECT_EQ(r.status, UpdateStatus::kNumericFailure);
  EXPECT_TRUE(x.nav.p_IB_I.allFinite());
  expectUntouched(x, before);
}

TEST(ReportedFailures, NanMeasurementNoiseIsANumericFailure) {
  FilterState x = randomState(0, false, 4);
  const FilterState before = x;
  MatX R = 0.01 * MatX::Identity(2, 2);
  R(1, 1) = std::numeric_limits<double>::quiet_NaN();
  const UpdateResult r = iekfUpdate(x, R, positionMeasurement(x.nav.p_IB_I.head<2>()), {});
  EXPECT_EQ(r.status, UpdateStatus::kNumericFailure);
  expectUntouched(x, before);
}

TEST(ReportedFailures, AnIndefiniteInnovationCovarianceIsRejectedNotInverted) {
  FilterState x = randomState(0, false, 5);
  x.P(0, 0) = -1.0;  // what bad noise and accepted outliers can leave behind
  const FilterState before = x;
  const UpdateResult r = iekfUpdate(x, 0.01 * MatX::Identity(2, 2),
                                    positionMeasurement(x.nav.p_IB_I.head<2>()), {});
  EXPECT_EQ(r.status, UpdateStatus::kNumericFailure);
  expectUntouched(x, before);
}

TEST(ReportedFailures, OutliersPassingAnOpenGateKeepTheCovariancePositiveSemiDefinite) {
  for (const bool joseph : {false, true}) {
    FilterState x = randomState(0, false, 6);
    IekfOptions o;
    o.chi2_threshold = 0.0;  // the gate open: every outlier is accepted
    o.joseph_form = joseph;
    o.max_iterations = 1;
    for (int k = 0; k < 200; ++k) {
      const Vec2 z = x.nav.p_IB_I.head<2>() + Vec2(k % 2 ? 1e3 : -1e3, 1e3);  // 1 km off
      ASSERT_EQ(iekfUpdate(x, 1e-6 * MatX::Identity(2, 2), positionMeasurement(z), o).status,
                UpdateStatus::kAccepted);
    }
    EXPECT_TRUE(x.P.allFinite()) << "joseph " << joseph;
    EXPECT_TRUE(x.nav.p_IB_I.allFinite());
    EXPECT_LT((x.P - x.P.transpose()).cwiseAbs().maxCoeff(), 1e-9 * x.P.cwiseAbs().maxCoeff());
    EXPECT_GT(smallestEigenvalue(x.P), -1e-9 * x.P.cwiseAbs().maxCoeff()) << "joseph " << joseph;
  }
}
