// Tests for estimator/src/update/iekf_update.cpp, the generic IEKF update: reset Jacobian against
// numeric, a linear measurement equals the Kalman filter, gating, iteration on a nonlinear
// measurement, invalid measurements, the covariance against its formula.
#include "rvio/estimator/update/iekf_update.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <tuple>

#include "support/filter_fixtures.h"
#include "support/jacobian_check.h"

using namespace rvio::estimator;
using rvio::test::randomState;

TEST(IekfUpdate, ResetJacobianMatchesNumeric) {
  const FilterState prior = randomState(5, true, 3);
  VecX delta = VecX::Random(prior.layout.dim()) * 0.3;
  const FilterState post = prior.boxPlus(delta);
  const MatX j = resetJacobian(prior, delta);
  // (prior ⊞ (δ + d)) ⊟ post; an empty slot's block is the identity by definition
  auto f = [&](const VecX& d) -> VecX {
    VecX e = prior.boxPlus(delta + d).boxMinus(post);
    for (int i = 0; i < prior.layout.num_features; ++i) {
      const int b = prior.layout.bearing(i);
      if (!prior.features[i].active) e.segment<3>(b) += d.segment<3>(b);
    }
    return e;
  };
  EXPECT_JACOBIAN_NEAR("reset Jacobian", j, f, VecX::Zero(prior.layout.dim()), 1e-6);
  // applyReset is the same J applied blockwise.
  MatX p = prior.P;
  applyReset(prior, delta, p);
  EXPECT_MATRIX_NEAR("applyReset", p, j * prior.P * j.transpose(), 1e-12);
}

namespace {

// z = A·(p, v) + noise, a linear measurement of position and velocity.
MeasurementFunction linearMeasurement(const Eigen::Matrix<double, 2, 6>& a, const Vec2& z) {
  return [a, z](const FilterState& x, VecX& r, MatX& H) {
    Eigen::Matrix<double, 6, 1> s;
    s << x.nav.p_IB_I, x.nav.v_B;
    r = a * s - z;
    H = MatX::Zero(2, x.layout.dim());
    H.leftCols<6>() = a;
    return true;
  };
}

}  // namespace

// The covariance update in the standard form P − K H P or in Joseph's form.
class IekfUpdateCovarianceForm : public ::testing::TestWithParam<bool> {
 protected:
  bool joseph() const { return GetParam(); }
};

INSTANTIATE_TEST_SUITE_P(Forms,
                         IekfUpdateCovarianceForm,
                         ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "Joseph" : "Standard";
                         });

TEST_P(IekfUpdateCovarianceForm, LinearMeasurementEqualsKalmanFilter) {
  FilterState x = randomState(3, false, 8);
  Eigen::Matrix<double, 2, 6> a;
  a << 1, 0, 0, 0.5, 0, 0, 0, 1, 1, 0, 0, -1;
  const Vec2 z(0.3, -0.4);
  const MatX R = 0.01 * MatX::Identity(2, 2);
  // Textbook KF on the vector part.
  MatX H = MatX::Zero(2, x.layout.dim());
  H.leftCols<6>() = a;
  Eigen::Matrix<double, 6, 1> s;
  s << x.nav.p_IB_I, x.nav.v_B;
  const MatX S = H * x.P * H.transpose() + R;
  const MatX K = x.P * H.transpose() * S.inverse();
  const VecX dx = K * (z - a * s);
  const MatX p_kf = x.P - K * H * x.P;
  const FilterState before = x;
  IekfOptions o;
  o.chi2_threshold = 0.0;
  o.joseph_form = joseph();
  const UpdateResult res = iekfUpdate(x, R, linearMeasurement(a, z), o);
  ASSERT_EQ(res.status, UpdateStatus::kAccepted);
  EXPECT_LT((x.boxMinus(before) - dx).norm(), 1e-9);
  EXPECT_LE(res.iterations, 2);
  // The reset rotates the attitude/bearing blocks; undo it to compare with the KF covariance.
  MatX j = resetJacobian(before, res.delta);
  EXPECT_MATRIX_NEAR("P against the KF's", x.P, j * p_kf * j.transpose(), 1e-9);
}

TEST(IekfUpdate, GatesOutliersAndLeavesStateUntouched) {
  FilterState x = randomState(2, false, 4);
  Eigen::Matrix<double, 2, 6> a = Eigen::Matrix<double, 2, 6>::Zero();
  a(0, 0) = 1;
  a(1, 1) = 1;
  const Vec2 z = x.nav.p_IB_I.head<2>() + Vec2(100.0, 0.0);  // 100 m off, σ ≈ 0.3 m
  const FilterState before = x;
  const UpdateResult res = iekfUpdate(x, 0.01 * MatX::Identity(2, 2), linearMeasurement(a, z), {});
  EXPECT_EQ(res.status, UpdateStatus::kGated);
  EXPECT_GT(res.mahalanobis2, 9.21);
  EXPECT_EQ(x.boxMinus(before).norm(), 0.0);
  EXPECT_EQ((x.P - before.P).norm(), 0.0);
}

TEST(IekfUpdate, IteratesToTheSolutionOfANonlinearMeasurement) {
  // Range to the origin measured precisely: the iterated update lands on the measured range.
  FilterState x = randomState(0, false, 12);
  x.P.setIdentity();
  const double z = x.nav.p_IB_I.norm() + 1.0;
  auto h = [z](const FilterState& s, VecX& r, MatX& H) {
    r = VecX::Constant(1, s.nav.p_IB_I.norm() - z);
    H = MatX::Zero(1, s.layout.dim());
    H.leftCols<3>() = s.nav.p_IB_I.normalized().transpose();
    return true;
  };
  IekfOptions o;
  o.chi2_threshold = 0.0;
  const UpdateResult res = iekfUpdate(x, 1e-8 * MatX::Identity(1, 1), h, o);
  ASSERT_EQ(res.status, UpdateStatus::kAccepted);
  EXPECT_NEAR(x.nav.p_IB_I.norm(), z, 1e-5);
  EXPECT_GE(res.iterations, 2);
}

TEST(IekfUpdate, InvalidAndNonFiniteMeasurementsAreRejected) {
  FilterState x = randomState(1, false, 1);
  const FilterState before = x;
  auto refuse = [](const FilterState&, VecX&, MatX&) { return false; };
  EXPECT_EQ(iekfUpdate(x, MatX::Identity(1, 1), refuse, {}).status, UpdateStatus::kInvalid);
  auto nan = [](const FilterState& s, VecX& r, MatX& H) {
    r = VecX::Constant(1, std::nan(""));
    H = MatX::Zero(1, s.layout.dim());
    return true;
  };
  EXPECT_EQ(iekfUpdate(x, MatX::Identity(1, 1), nan, {}).status, UpdateStatus::kNumericFailure);
  EXPECT_EQ(x.boxMinus(before).norm(), 0.0);
}

TEST(IekfUpdate, MeasurementOfMiddleColumnsOnlyEqualsTheDenseKalmanFilter) {
  // H non-zero only in a block in the middle (as a photometric row on one feature's bearing):
  // the update takes the P Hᵀ of those columns only and must equal the textbook dense KF.
  const FilterState before = randomState(3, false, 9);
  const int at = before.layout.bearing(1);
  MatX H = MatX::Zero(2, before.layout.dim());
  H.block<2, 2>(0, at) << 1.0, 0.2, -0.3, 0.8;
  H(1, at + 2) = 0.5;  // and the feature's inverse distance
  const Vec2 z(0.02, -0.01);
  const MatX R = 1e-4 * MatX::Identity(2, 2);
  // linear in the error state: r(x) = H (x ⊟ x₀) − z
  auto h = [&](const FilterState& s, VecX& r, MatX& jac) {
    r = H * s.boxMinus(before) - z;
    jac = H;
    return true;
  };
  const MatX S = H * before.P * H.transpose() + R;
  const MatX K = before.P * H.transpose() * S.inverse();
  const VecX dx = K * z;
  const MatX p_kf = before.P - K * H * before.P;
  FilterState x = before;
  IekfOptions o;
  o.chi2_threshold = 0.0;
  const UpdateResult res = iekfUpdate(x, R, h, o);
  ASSERT_EQ(res.status, UpdateStatus::kAccepted);
  EXPECT_LT((res.delta - dx).norm(), 1e-9);
  const MatX j = resetJacobian(before, res.delta);
  EXPECT_MATRIX_NEAR("P against the dense KF's", x.P, j * p_kf * j.transpose(), 1e-9);
}

namespace {

/// Exactly equal means (same bits, not merely close).
void expectSameMean(const FilterState& a, const FilterState& b) {
  EXPECT_EQ(a.nav.p_IB_I, b.nav.p_IB_I);
  EXPECT_EQ(a.nav.v_B, b.nav.v_B);
  EXPECT_EQ(a.nav.q_IB.coeffs(), b.nav.q_IB.coeffs());
  EXPECT_EQ(a.camera.q_BS.coeffs(), b.camera.q_BS.coeffs());
  ASSERT_EQ(a.features.size(), b.features.size());
  for (std::size_t i = 0; i < a.features.size(); ++i) {
    EXPECT_EQ(a.features[i].bearing.quaternion().coeffs(), b.features[i].bearing.quaternion().coeffs());
    EXPECT_EQ(a.features[i].inv_distance, b.features[i].inv_distance);
  }
}

/// Exactly equal means and covariances: the same arithmetic on the same inputs.
void expectIdentical(const FilterState& a, const FilterState& b) {
  expectSameMean(a, b);
  EXPECT_EQ(a.P, b.P);
}

/// A nonlinear measurement z of one feature's bearing: its unit vector's x and y.
MeasurementFunction bearingMeasurement(int slot, const Vec2& z) {
  return [slot, z](const FilterState& s, VecX& r, MatX& H) {
    const Bearing& mu = s.features[slot].bearing;
    r = mu.vector().head<2>() - z;
    H = MatX::Zero(2, s.layout.dim());
    H.block<2, 2>(0, s.layout.bearing(slot)) = mu.derivative().topRows<2>();
    return true;
  };
}

}  // namespace

TEST(IekfUpdate, IteratingOnTheMeasuredFeatureOnlyEqualsFullStateIterations) {
  // A nonlinear measurement of one feature's bearing (its unit vector's x and y), far enough from
  // the prior to need several iterations. With measured_feature the iterations move only that
  // slot; the update, its iterations and what `accept` sees must be exactly the full-state ones.
  const FilterState before = randomState(6, true, 21);
  const int slot = 4;
  const Vec2 z = before.features[slot].bearing.vector().head<2>() + Vec2(0.03, -0.02);
  const MeasurementFunction h = bearingMeasurement(slot, z);
  std::vector<FilterState> seen;
  IekfOptions o;
  o.chi2_threshold = 0.0;
  o.stop_norm = 1e-12;
  o.accept = [&](const FilterState& c) {
    seen.push_back(c);
    return true;
  };
  FilterState full = before, one = before;
  const UpdateResult res_full = iekfUpdate(full, 1e-6 * MatX::Identity(2, 2), h, o);
  o.measured_feature = slot;
  const UpdateResult res_one = iekfUpdate(one, 1e-6 * MatX::Identity(2, 2), h, o);
  ASSERT_EQ(res_full.status, UpdateStatus::kAccepted);
  ASSERT_EQ(res_one.status, UpdateStatus::kAccepted);
  EXPECT_GE(res_full.iterations, 3);
  EXPECT_EQ(res_one.iterations, res_full.iterations);
  EXPECT_EQ(res_one.delta, res_full.delta);
  EXPECT_EQ(res_one.mahalanobis2, res_full.mahalanobis2);
  expectIdentical(one, full);
  ASSERT_EQ(seen.size(), 2u);
  expectIdentical(seen[1], seen[0]);  // accept gets the full x̂ ⊞ e either way (P is not set)
  // and the update moved the other slots too (the correlations), so those were really applied
  EXPECT_NE(one.features[1].inv_distance, before.features[1].inv_distance);
}

TEST(IekfUpdate, UpdatingIntoAnotherStateEqualsTheInPlaceUpdateAndKeepsThePrior) {
  const FilterState before = randomState(4, false, 17);
  Eigen::Matrix<double, 2, 6> a;
  a << 1, 0, 0.2, 0.5, 0, 0, 0, 1, 1, 0, 0.3, -1;
  IekfOptions o;
  o.chi2_threshold = 0.0;
  o.initial_delta = 0.01 * VecX::Random(before.layout.dim());
  FilterState in_place = before;
  const UpdateResult res_in_place = iekfUpdate(in_place, 0.01 * MatX::Identity(2, 2),
                                               linearMeasurement(a, Vec2(0.3, -0.4)), o);
  FilterState posterior;
  const UpdateResult res = iekfUpdate(before, posterior, 0.01 * MatX::Identity(2, 2),
                                      linearMeasurement(a, Vec2(0.3, -0.4)), o);
  ASSERT_EQ(res.status, UpdateStatus::kAccepted);
  EXPECT_EQ(res.delta, res_in_place.delta);
  expectIdentical(posterior, in_place);
  // a gated update leaves the posterior alone
  FilterState untouched;
  o.chi2_threshold = 1e-12;
  EXPECT_EQ(iekfUpdate(before, untouched, 0.01 * MatX::Identity(2, 2),
                       linearMeasurement(a, Vec2(30.0, -40.0)), o)
                .status,
            UpdateStatus::kGated);
  EXPECT_EQ(untouched.P.size(), 0);
}

// The hand-written P − K (P Hᵀ)ᵀ for one and two rows (and Eigen's for more) against Eigen's
// expression: each entry is a sum of m + 1 products, so another order or kernel of the same sums
// may change it by a few ulps of their magnitudes, no more. Sizes of the vision (96) and radar
// (102) layouts and odd ones, m = 1, 2, 3 rows.
class IekfUpdateSizes : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(IekfUpdateSizes, CovarianceAfterAnUpdateMatchesTheEigenExpression) {
  const auto [n, m] = GetParam();
  const MatX a = MatX::Random(n, n);
  const MatX P = a * a.transpose();
  const MatX pht = MatX::Random(n, m);
  const MatX K = 0.1 * MatX::Random(n, m);
  const double magnitude = (P.cwiseAbs() + K.cwiseAbs() * pht.cwiseAbs().transpose()).maxCoeff();
  EXPECT_MATRIX_NEAR("P − K (P Hᵀ)ᵀ",
                     covarianceAfterUpdate(P, K, pht),
                     P - K * pht.transpose(),
                     rvio::test::reorderingTolerance(m + 1, magnitude));
}

INSTANTIATE_TEST_SUITE_P(StateAndMeasurement,
                         IekfUpdateSizes,
                         ::testing::Combine(::testing::Values(7, 21, 96, 102),
                                            ::testing::Values(1, 2, 3)),
                         [](const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
                           return "State" + std::to_string(std::get<0>(info.param)) + "Rows" +
                                  std::to_string(std::get<1>(info.param));
                         });

// A seed search keeps only the mean of each accepted seed and finishes the covariance of the one
// it keeps: the same mean (the iterations are the same), and the same covariance, reset and
// symmetrisation included, to the rounding of its n-term products (a few ulps of P per term).
TEST_P(IekfUpdateCovarianceForm, DeferredCovarianceFinishedLaterMatchesTheImmediateUpdate) {
  const FilterState before = randomState(6, true, 29);
  const int slot = 2;
  const Vec2 z = before.features[slot].bearing.vector().head<2>() + Vec2(0.02, 0.01);
  const MeasurementFunction h = bearingMeasurement(slot, z);
  const MatX R = 1e-4 * MatX::Identity(2, 2);
  IekfOptions o;
  o.chi2_threshold = 0.0;
  o.joseph_form = joseph();
  o.measured_feature = slot;
  FilterState immediate;
  const UpdateResult res_now = iekfUpdate(before, immediate, R, h, o);
  o.defer_covariance = true;
  FilterState deferred;
  const UpdateResult res = iekfUpdate(before, deferred, R, h, o);
  ASSERT_EQ(res.status, UpdateStatus::kAccepted);
  EXPECT_GE(res.iterations, 2);
  EXPECT_EQ(res.delta, res_now.delta);
  EXPECT_EQ(deferred.P.size(), 0);  // the mean only, until finished
  finishCovariance(before, R, res, o, deferred);
  expectSameMean(deferred, immediate);
  const int n = before.layout.dim();
  EXPECT_MATRIX_NEAR("P finished later",
                     deferred.P,
                     immediate.P,
                     rvio::test::reorderingTolerance(n, immediate.P.cwiseAbs().maxCoeff()));
  EXPECT_NE(deferred.P, before.P);
  EXPECT_EQ(res_now.pending.pht.size(), 0);  // nothing kept without defer_covariance
}

TEST(IekfUpdate, DeferringTheCovarianceNeedsAPosteriorApartFromThePrior) {
  const FilterState before = randomState(6, true, 29);
  IekfOptions o;
  o.defer_covariance = true;
  FilterState x = before;
  EXPECT_THROW(iekfUpdate(x, 1e-4 * MatX::Identity(2, 2), bearingMeasurement(2, Vec2::Zero()), o),
               std::invalid_argument);  // would lose the prior's P
}
