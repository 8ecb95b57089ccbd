// IMU propagation: numerical Jacobians of F and G (nav and feature blocks), feature dynamics
// against geometry, IMU-only motion against analytic solutions, a stationary IMU.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstring>

#include "rvio/core/conventions.h"
#include "rvio/estimator/filter.h"
#include "rvio/estimator/propagation/propagation_model.h"
#include "support/filter_fixtures.h"
#include "support/numeric_diff.h"

using namespace rvio::estimator;
using rvio::test::numericJacobian;
using rvio::test::randomState;

namespace {

const Vec3 kAcc(0.3, -0.5, 9.6);
const Vec3 kGyr(0.4, -0.7, 1.1);

FilterState stepped(FilterState x, const Vec3& acc, const Vec3& gyr, double dt) {
  propagateMean(x, acc, gyr, dt);
  return x;
}

}  // namespace

TEST(Propagation, TransitionJacobianMatchesNumeric) {
  for (bool radar : {false, true}) {
    for (double dt : {0.005, 0.1}) {
      const FilterState x = randomState(6, radar, 42);
      MatX F, G;
      propagationJacobians(x, kAcc, kGyr, dt, F, G);
      const FilterState ref = stepped(x, kAcc, kGyr, dt);
      auto f = [&](const VecX& d) -> VecX {
        return stepped(x.boxPlus(d), kAcc, kGyr, dt).boxMinus(ref);
      };
      MatX num = numericJacobian(f, x.layout.dim(), 1e-6);
      for (int i = 0; i < x.layout.num_features; ++i) {  // empty slots: identity by definition
        if (!x.features[i].active) num.block<3, 3>(x.layout.bearing(i), x.layout.bearing(i)).setIdentity();
      }
      // Inactive slots have no meaning; compare only active columns/rows (they are identity).
      double worst = 0.0;
      int wr = 0, wc = 0;
      for (int r = 0; r < F.rows(); ++r) {
        for (int c = 0; c < F.cols(); ++c) {
          const double e = std::abs(F(r, c) - num(r, c));
          if (e > worst) worst = e, wr = r, wc = c;
        }
      }
      EXPECT_LT(worst, 1e-6) << "dt " << dt << " radar " << radar << " worst at (" << wr << ","
                             << wc << ") F=" << F(wr, wc) << " num=" << num(wr, wc);
    }
  }
}

TEST(Propagation, NoiseJacobianMatchesNumeric) {
  const double dt = 0.05;
  const FilterState x = randomState(5, false, 9);
  MatX F, G;
  propagationJacobians(x, kAcc, kGyr, dt, F, G);
  const FilterState ref = stepped(x, kAcc, kGyr, dt);
  // The accelerometer increment η_v and the gyro increment η_θ enter as f̃ dt + η_v, ω̃ dt + η_θ.
  auto f = [&](const VecX& eta) -> VecX {
    const Vec3 acc = kAcc + eta.head<3>() / dt;
    const Vec3 gyr = kGyr + eta.tail<3>() / dt;
    return stepped(x, acc, gyr, dt).boxMinus(ref);
  };
  const MatX num = numericJacobian(f, 6, 1e-7);
  EXPECT_LT((num - G.middleCols<6>(StateLayout::kVel)).cwiseAbs().maxCoeff(), 1e-6)
      << (num - G.middleCols<6>(StateLayout::kVel));
  // Every other noise increment is added to its own block.
  MatX rest = G;
  rest.middleCols<6>(StateLayout::kVel) = MatX::Identity(G.rows(), G.cols()).middleCols<6>(3);
  EXPECT_LT((rest - MatX::Identity(G.rows(), G.cols())).cwiseAbs().maxCoeff(), 0.0 + 1e-15);
}

TEST(Propagation, StructuredCovarianceEqualsDenseFormula) {
  FilterState x = randomState(7, true, 5);
  const double dt = 0.04;
  MatX F, G;
  propagationJacobians(x, kAcc, kGyr, dt, F, G);
  const VecX psd = noiseDensities(x, ProcessNoise::rovio(), true);
  const MatX dense = F * x.P * F.transpose() + G * (psd * dt).asDiagonal() * G.transpose();
  propagateCovariance(x, F, G, psd, dt);
  EXPECT_LT((x.P - dense).cwiseAbs().maxCoeff(), 1e-12);
}

// The row-structured F P Fᵀ (only the rows F mixes are multiplied, the identity rows copied) and
// the noise product on the rows where G's velocity/attitude columns are not zero give the same
// bits as multiplying a copy of P row block by row block and adding the dense noise product: the
// same products in the same order, no shortcut that changes a sum, −0 entries included (the dense
// GEMM adds +0 to them), and with every slot empty (the block then too small for Eigen's GEMM).
TEST(Propagation, StructuredCovarianceIsBitwiseTheRowBlockProduct) {
  for (int variant = 0; variant < 4; ++variant) {
    const bool radar = variant % 2 == 1;
    FilterState x = randomState(9, radar, 17 + variant);
    if (variant == 3) {
      for (int i = 0; i < x.layout.num_features; ++i) {
        x.features[i].active = false;
        x.resetFeatureCovariance(i, 0.0, 0.0);
      }
    }
    const int e = StateLayout::kCamPos, empty = x.layout.bearing(3);  // slot 3 is empty
    x.P(e, e + 1) = x.P(e + 1, e) = -0.0;
    x.P(empty, empty + 1) = x.P(empty + 1, empty) = -0.0;
    const double dt = 0.03;
    MatX F, G;
    propagationJacobians(x, kAcc, kGyr, dt, F, G);
    const VecX psd = noiseDensities(x, ProcessNoise::rovio(), true);
    const StateLayout& l = x.layout;
    auto rowBlocks = [&](const MatX& A) {
      MatX out = A;
      out.topRows<StateLayout::kNavDim>().noalias() =
          F.topLeftCorner<StateLayout::kNavDim, StateLayout::kNavDim>() *
          A.topRows<StateLayout::kNavDim>();
      for (int i = 0; i < l.num_features; ++i) {
        if (!x.features[i].active) continue;
        const int b = l.bearing(i);
        out.middleRows<3>(b).noalias() =
            F.block<3, StateLayout::kNavDim>(b, 0) * A.topRows<StateLayout::kNavDim>() +
            F.block<3, 6>(b, StateLayout::kCamPos) * A.middleRows<6>(StateLayout::kCamPos) +
            F.block<3, 3>(b, b) * A.middleRows<3>(b);
      }
      return out;
    };
    const MatX fp = rowBlocks(x.P);
    MatX expected = rowBlocks(fp.transpose());
    VecX diag = psd * dt;
    diag.segment<6>(StateLayout::kVel).setZero();
    expected.diagonal() += diag;
    const Eigen::Matrix<double, Eigen::Dynamic, 6> gv = G.middleCols<6>(StateLayout::kVel);
    const Eigen::Matrix<double, 6, 1> q6 = psd.segment<6>(StateLayout::kVel) * dt;
    expected.noalias() += gv * q6.asDiagonal() * gv.transpose();
    FilterState y = x;
    y.P = expected;
    y.symmetrize();
    propagateCovariance(x, F, G, psd, dt);
    ASSERT_EQ(x.P.rows(), y.P.rows());
    int differing = 0;
    for (int r = 0; r < x.P.rows(); ++r) {
      for (int c = 0; c < x.P.cols(); ++c) {
        differing += std::memcmp(&x.P(r, c), &y.P(r, c), sizeof(double)) != 0;
      }
    }
    EXPECT_EQ(differing, 0) << "variant " << variant;
  }
}

// A static world point seen from a camera on a rigidly moving body: the propagated bearing and
// inverse distance follow the true geometry.
TEST(Propagation, FeatureDynamicsFollowGeometry) {
  FilterState x(StateLayout(1, false));
  x.camera.q_BS = expQuat(Vec3(-M_PI / 2, 0, 0)) * expQuat(Vec3(0, 0, -M_PI / 2));
  x.camera.p_BS_B = Vec3(0.1, 0.02, -0.05);
  x.nav.v_B = Vec3(1.5, -0.3, 0.2);
  x.nav.q_IB = expQuat(Vec3(0.1, 0.2, 0.3));
  const Vec3 gyr(0.3, -0.2, 0.6);
  const Vec3 p_C0(0.5, -0.3, 4.0);
  x.features[0].active = true;
  x.features[0].bearing = Bearing::fromVector(p_C0);
  x.features[0].inv_distance = 1.0 / p_C0.norm();
  const Vec3 p_I = x.nav.p_IB_I + x.nav.q_IB * (x.camera.q_BS * p_C0 + x.camera.p_BS_B);
  const int steps = 2000;
  const double dt = 1e-3;
  for (int k = 0; k < steps; ++k) {
    // keep the body velocity constant in B: feed the specific force that does so
    const Vec3 f = gyr.cross(x.nav.v_B) - (x.nav.q_IB.conjugate() * Vec3(0, 0, -rvio::kGravity));
    propagateMean(x, f, gyr, dt);
  }
  const Vec3 p_C = x.camera.q_BS.conjugate() *
                   (x.nav.q_IB.conjugate() * (p_I - x.nav.p_IB_I) - x.camera.p_BS_B);
  EXPECT_LT((x.features[0].bearing.vector() - p_C.normalized()).norm(), 2e-3);
  EXPECT_NEAR(1.0 / x.features[0].inv_distance, p_C.norm(), 5e-3 * p_C.norm());
}

namespace {

FilterConfig testConfig() {
  FilterConfig c;
  c.max_features = 0;
  return c;
}

ImuBuffer constantImu(const Vec3& acc, const Vec3& gyr, double seconds, double rate_hz) {
  ImuBuffer b;
  const int n = static_cast<int>(seconds * rate_hz) + 1;
  for (int k = 0; k < n; ++k) {
    rvio::ImuSample s;
    s.t_ns = rvio::secondsToNs(k / rate_hz);
    s.acc_B = acc;
    s.gyr_B = gyr;
    b.push(s);
  }
  return b;
}

}  // namespace

TEST(Propagation, ImuOnlyConstantAccelerationMatchesAnalytic) {
  const Vec3 a_I(0.5, -0.2, 0.3);
  const Vec3 acc_B = a_I + Vec3(0, 0, rvio::kGravity);  // body axes = world axes
  const ImuBuffer imu = constantImu(acc_B, Vec3::Zero(), 4.0, 200.0);
  Filter filter(testConfig());
  filter.initialize(0, Vec3(0, 0, 1));
  for (int k = 1; k <= 40; ++k) ASSERT_TRUE(filter.propagateTo(imu, rvio::secondsToNs(0.1 * k)));
  const double t = 4.0;
  const NavState& n = filter.state().nav;
  EXPECT_LT((n.v_B - a_I * t).norm(), 1e-9);
  // Euler position integration: error O(dt) · v; 200 Hz gives < 1 cm over 4 s.
  EXPECT_LT((n.p_IB_I - 0.5 * a_I * t * t).norm(), 0.01);
}

TEST(Propagation, ImuOnlyCoordinatedTurnMatchesCircle) {
  const double speed = 2.0, rate = 0.5;
  const Vec3 w(0, 0, rate), v(speed, 0, 0);
  const Vec3 acc_B = w.cross(v) + Vec3(0, 0, rvio::kGravity);
  const ImuBuffer imu = constantImu(acc_B, w, 6.0, 1000.0);
  Filter filter(testConfig());
  filter.initialize(0, Vec3(0, 0, 1));
  filter.state().nav.v_B = v;
  ASSERT_TRUE(filter.propagateTo(imu, rvio::secondsToNs(6.0)));
  const double t = 6.0, radius = speed / rate;
  const Vec3 expected(radius * std::sin(rate * t), radius * (1 - std::cos(rate * t)), 0);
  const NavState& n = filter.state().nav;
  EXPECT_LT((n.p_IB_I - expected).norm(), 0.02) << n.p_IB_I.transpose();
  EXPECT_LT((n.v_B - v).norm(), 1e-3);
  EXPECT_NEAR(logQuat(n.q_IB).z(), rate * t, 1e-9);
}

TEST(Propagation, StationaryTiltedImuStaysStill) {
  const Quat q_IB = expQuat(Vec3(0.3, -0.2, 0.0));
  const Vec3 acc_B = q_IB.conjugate() * Vec3(0, 0, rvio::kGravity);
  const ImuBuffer imu = constantImu(acc_B, Vec3::Zero(), 10.0, 200.0);
  FilterConfig c = testConfig();
  Filter filter(c);
  filter.initialize(0, acc_B);
  for (int k = 1; k <= 100; ++k) ASSERT_TRUE(filter.propagateTo(imu, rvio::secondsToNs(0.1 * k)));
  const NavState& n = filter.state().nav;
  EXPECT_LT(n.p_IB_I.norm(), 1e-9);
  EXPECT_LT(n.v_B.norm(), 1e-9);
  // Roll and pitch from gravity alignment: R_IB f points up.
  EXPECT_LT(((n.q_IB * acc_B).normalized() - Vec3::UnitZ()).norm(), 1e-12);
  // The covariance grows, stays symmetric and positive definite.
  const MatX& P = filter.state().P;
  EXPECT_LT((P - P.transpose()).norm(), 1e-15);
  EXPECT_GT(P(0, 0), c.init.pos);
  Eigen::SelfAdjointEigenSolver<MatX> es(P.topLeftCorner(15, 15));
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

TEST(Propagation, RefusesIntervalsTheImuDoesNotCover) {
  const ImuBuffer imu = constantImu(Vec3(0, 0, rvio::kGravity), Vec3::Zero(), 1.0, 100.0);
  Filter filter(testConfig());
  filter.initialize(rvio::secondsToNs(0.5), Vec3(0, 0, 1));
  EXPECT_FALSE(filter.propagateTo(imu, rvio::secondsToNs(2.0)));
  EXPECT_FALSE(filter.propagateTo(imu, rvio::secondsToNs(0.4)));
  EXPECT_TRUE(filter.propagateTo(imu, rvio::secondsToNs(0.9)));
}
