// Tests for estimator/src/propagation/propagation_model.cpp, the IMU propagation of the mean and
// covariance: numerical Jacobians of F and G (nav and feature blocks), the structured covariance
// against the dense formula, feature dynamics against geometry.
#include "rvio/estimator/propagation/propagation_model.h"

#include <gtest/gtest.h>

#include <tuple>

#include "rvio/core/conventions.h"
#include "support/filter_fixtures.h"
#include "support/jacobian_check.h"

using namespace rvio::estimator;
using rvio::test::randomState;

namespace {

const Vec3 kAcc(0.3, -0.5, 9.6);
const Vec3 kGyr(0.4, -0.7, 1.1);

FilterState stepped(FilterState x, const Vec3& acc, const Vec3& gyr, double dt) {
  propagateMean(x, acc, gyr, dt);
  return x;
}

}  // namespace

// Without and with the radar extrinsics in the state, a short and a long step.
class PropagationLayoutAndStep : public ::testing::TestWithParam<std::tuple<bool, double>> {};

TEST_P(PropagationLayoutAndStep, TransitionJacobianMatchesNumeric) {
  const auto [radar, dt] = GetParam();
  const FilterState x = randomState(6, radar, 42);
  MatX F, G;
  propagationJacobians(x, kAcc, kGyr, dt, F, G);
  const FilterState ref = stepped(x, kAcc, kGyr, dt);
  // step(x ⊞ d) ⊟ step(x); an empty slot's block is the identity by definition
  auto f = [&](const VecX& d) -> VecX {
    VecX e = stepped(x.boxPlus(d), kAcc, kGyr, dt).boxMinus(ref);
    for (int i = 0; i < x.layout.num_features; ++i) {
      const int b = x.layout.bearing(i);
      if (!x.features[i].active) e.segment<3>(b) += d.segment<3>(b);
    }
    return e;
  };
  EXPECT_JACOBIAN_NEAR("F", F, f, VecX::Zero(x.layout.dim()), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    LayoutsAndSteps,
    PropagationLayoutAndStep,
    ::testing::Combine(::testing::Bool(), ::testing::Values(0.005, 0.1)),
    [](const ::testing::TestParamInfo<std::tuple<bool, double>>& info) {
      return std::string(std::get<0>(info.param) ? "WithRadar" : "CameraOnly") + "Dt" +
             std::to_string(static_cast<int>(std::get<1>(info.param) * 1000.0)) + "ms";
    });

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
  const MatX g_imu = G.middleCols<6>(StateLayout::kVel);
  EXPECT_JACOBIAN_NEAR("G of the IMU increments", g_imu, f, VecX::Zero(6), 1e-6, 1e-7);
  // Every other noise increment is added to its own block.
  MatX rest = G;
  rest.middleCols<6>(StateLayout::kVel) = MatX::Identity(G.rows(), G.cols()).middleCols<6>(3);
  EXPECT_MATRIX_NEAR("G of the other increments", rest, MatX::Identity(G.rows(), G.cols()), 1e-15);
}

TEST(Propagation, StructuredCovarianceEqualsDenseFormula) {
  FilterState x = randomState(7, true, 5);
  const double dt = 0.04;
  MatX F, G;
  propagationJacobians(x, kAcc, kGyr, dt, F, G);
  const VecX psd = noiseDensities(x, ProcessNoise::rovio(), true);
  const MatX dense = F * x.P * F.transpose() + G * (psd * dt).asDiagonal() * G.transpose();
  propagateCovariance(x, F, G, psd, dt);
  EXPECT_MATRIX_NEAR("F P Fᵀ + G Q Gᵀ", x.P, dense, 1e-12);
}

// The row-structured F P Fᵀ (only the rows F mixes are multiplied, the identity rows copied) and
// the noise product on the rows where G's velocity/attitude columns are not zero against
// multiplying a copy of P row block by row block and adding the dense noise product: the same
// products, summed perhaps in another order or kernel, so equal to a few ulps of their magnitudes
// per term. With every slot empty the blocks are too small for Eigen's GEMM.
struct CovarianceCase {
  const char* name;
  bool radar;
  unsigned seed;
  bool every_slot_empty;
};

class PropagationCovariance : public ::testing::TestWithParam<CovarianceCase> {};

TEST_P(PropagationCovariance, StructuredCovarianceMatchesTheRowBlockProduct) {
  const CovarianceCase& c = GetParam();
  FilterState x = randomState(9, c.radar, c.seed);
  if (c.every_slot_empty) {
    for (int i = 0; i < x.layout.num_features; ++i) {
      x.features[i].active = false;
      x.resetFeatureCovariance(i, 0.0, 0.0);
    }
  }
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
  // each entry: two n-term products (F P, then · Fᵀ) and the noise terms
  const MatX magnitude = F.cwiseAbs() * x.P.cwiseAbs() * F.cwiseAbs().transpose() +
                         G.cwiseAbs() * (psd * dt).asDiagonal() * G.cwiseAbs().transpose();
  const double tol = rvio::test::reorderingTolerance(2 * l.dim(), magnitude.maxCoeff());
  propagateCovariance(x, F, G, psd, dt);
  EXPECT_MATRIX_NEAR("P after propagation", x.P, y.P, tol);
}

INSTANTIATE_TEST_SUITE_P(Layouts,
                         PropagationCovariance,
                         ::testing::Values(CovarianceCase{"CameraOnly", false, 17, false},
                                           CovarianceCase{"WithRadar", true, 18, false},
                                           CovarianceCase{"CameraOnlyOtherSeed", false, 19, false},
                                           CovarianceCase{
                                               "WithRadarEverySlotEmpty", true, 20, true}),
                         [](const ::testing::TestParamInfo<CovarianceCase>& info) {
                           return std::string(info.param.name);
                         });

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
