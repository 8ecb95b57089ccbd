// Tests for eval/src/consistency.cpp: the NEES of known errors in a rotated and shifted estimator
// frame, the χ² band of the average over runs, and the CSV files.
#include "rvio/eval/consistency.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <limits>

#include "../../support/files.h"

using namespace rvio;
using namespace rvio::eval;

namespace {

// Ground truth: 10 s at 200 Hz flying along world x at 2 m/s, 1 m up, the body yawed 90° (so its
// body velocity is (0, −2, 0)).
Trajectory groundTruth() {
  Trajectory gt;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  for (int k = 0; k <= 2000; ++k) {
    StampedPose p;
    p.t_ns = 5'000'000LL * k;
    p.p_IB_I = Eigen::Vector3d(2.0 * nsToSeconds(p.t_ns), 0, 1);
    p.q_IB = q;
    gt.push_back(p);
  }
  return gt;
}

// The estimator's frame: yawed −30° and shifted from the world (its own start at the origin).
const Eigen::AngleAxisd kYaw(-M_PI / 6, Eigen::Vector3d::UnitZ());
const Eigen::Vector3d kShift(5, -3, -1);

StampedPose inEstimatorFrame(const StampedPose& world) {
  StampedPose e = world;
  e.p_IB_I = kYaw * world.p_IB_I + kShift;
  e.q_IB = Eigen::Quaterniond(kYaw) * world.q_IB;
  return e;
}

}  // namespace

TEST(Nees, OfKnownErrorsInTheEstimatorsOwnFrame) {
  const Trajectory gt = groundTruth();
  Trajectory estimate = {inEstimatorFrame(gt[0])};  // no error at the first pose: the alignment
  std::vector<CovarianceRecord> cov;
  CovarianceRecord c0;
  c0.t_ns = gt[0].t_ns;
  c0.v_B = Eigen::Vector3d(0, -2, 0);
  c0.P_pos = c0.P_att = c0.P_vel = Eigen::Matrix3d::Identity();
  cov.push_back(c0);

  // at 4 s: 0.3 m off along world x, attitude 0.02 rad off about body z, body velocity 0.1 m/s
  StampedPose wrong = gt[800];
  wrong.p_IB_I += Eigen::Vector3d(-0.3, 0, 0);  // δp = p_true − p_est = (0.3, 0, 0)
  wrong.q_IB = gt[800].q_IB * Eigen::Quaterniond(Eigen::AngleAxisd(-0.02, Eigen::Vector3d::UnitZ()));
  estimate.push_back(inEstimatorFrame(wrong));
  CovarianceRecord c1;
  c1.t_ns = gt[800].t_ns;
  c1.v_B = Eigen::Vector3d(0, -2, 0.1);  // δv = (0, 0, −0.1)
  // P_pos in the estimator's frame: σ 0.1 m along world x (σ 1 m across), rotated into it
  const Eigen::Matrix3d R = kYaw.toRotationMatrix();
  c1.P_pos = R * Eigen::Vector3d(0.01, 1, 1).asDiagonal() * R.transpose();
  c1.P_att = Eigen::Vector3d(1, 1, 0.0001).asDiagonal();  // σ 0.01 rad about z
  c1.P_vel = Eigen::Vector3d(1, 1, 0.04).asDiagonal();    // σ 0.2 m/s along z
  cov.push_back(c1);
  CovarianceRecord not_in_estimate = c1;
  not_in_estimate.t_ns += 1;
  cov.push_back(not_in_estimate);

  const std::vector<NeesRecord> n = computeNees(gt, estimate, cov);
  ASSERT_EQ(n.size(), 2u);
  EXPECT_NEAR(n[0].pos, 0.0, 1e-12);
  EXPECT_NEAR(n[0].att, 0.0, 1e-12);
  EXPECT_NEAR(n[0].vel, 0.0, 1e-9);  // the truth's velocity from ±5 ms differences
  EXPECT_EQ(n[1].t_ns, gt[800].t_ns);
  EXPECT_NEAR(n[1].pos, 0.3 * 0.3 / 0.01, 1e-9);     // 9
  EXPECT_NEAR(n[1].att, 0.02 * 0.02 / 0.0001, 1e-6);  // 4
  EXPECT_NEAR(n[1].vel, 0.1 * 0.1 / 0.04, 1e-9);      // 0.25
}

TEST(Nees, NotPositiveDefiniteIsNaN) {
  const Trajectory gt = groundTruth();
  CovarianceRecord c;
  c.t_ns = gt[0].t_ns;
  c.P_pos = Eigen::Matrix3d::Zero();
  c.P_att = c.P_vel = Eigen::Matrix3d::Identity();
  const auto n = computeNees(gt, {gt[0]}, {c});
  ASSERT_EQ(n.size(), 1u);
  EXPECT_TRUE(std::isnan(n[0].pos));
  EXPECT_FALSE(std::isnan(n[0].att));
}

TEST(AverageNees, AveragesRunsPerBinWithTheChiSquareBandOfThatMany) {
  // ten runs of NEES 1, 2, ..., 10 in bin 0; only the first three reach bin 1
  std::vector<std::vector<NeesRecord>> runs;
  for (int i = 1; i <= 10; ++i) {
    std::vector<NeesRecord> run = {{0, double(i), 3.0, 2.0 * i}, {100'000'000, 99, 99, 99}};
    if (i <= 3) run.push_back({600'000'000, 3.0 * i, 0.0, 1.0});
    runs.push_back(run);
  }
  const std::vector<AverageNees> a = averageNees(runs, 0.5);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].t_s, 0.0);
  EXPECT_EQ(a[0].runs, 10);
  EXPECT_NEAR(a[0].pos, 5.5, 1e-12);  // the second record in the bin does not count
  EXPECT_NEAR(a[0].att, 3.0, 1e-12);
  EXPECT_NEAR(a[0].vel, 11.0, 1e-12);
  // χ²(30) at 2.5 % and 97.5 % over 10 runs (tabled: 16.791, 46.979)
  EXPECT_NEAR(a[0].lower, 1.679077227, 1e-8);
  EXPECT_NEAR(a[0].upper, 4.697924224, 1e-8);
  EXPECT_EQ(a[1].t_s, 0.5);
  EXPECT_EQ(a[1].runs, 3);
  EXPECT_NEAR(a[1].pos, 6.0, 1e-12);
  // χ²(9): 2.700389, 19.022768 (tabled), over 3
  EXPECT_NEAR(a[1].lower, 2.700389 / 3, 1e-6);
  EXPECT_NEAR(a[1].upper, 19.022768 / 3, 1e-6);
}

TEST(ConsistencyFiles, RoundTripAndMalformedRowsNameTheLine) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/consistency";
  std::filesystem::create_directories(dir);
  CovarianceRecord c;
  c.t_ns = 1'234'500'000;
  c.v_B = Eigen::Vector3d(1, -2, 0.5);
  c.P_pos << 1, 0.1, 0.2, 0.1, 2, 0.3, 0.2, 0.3, 3;
  c.P_att = 1e-4 * Eigen::Matrix3d::Identity();
  c.P_vel = 0.25 * Eigen::Matrix3d::Identity();
  writeCovarianceCsv(dir + "/radvio_covariance.csv", {c, c});
  const auto back = readCovarianceCsv(dir + "/radvio_covariance.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].t_ns, c.t_ns);
  EXPECT_TRUE(back[1].P_pos.isApprox(c.P_pos, 1e-9));
  EXPECT_EQ(back[1].P_pos(2, 1), 0.3);
  EXPECT_TRUE(back[1].v_B.isApprox(c.v_B, 1e-9));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  writeNeesCsv(dir + "/radvio_nees.csv", {{c.t_ns, 2.5, 3.25, 1.0}, {c.t_ns + 1, 1.0, 2.0, nan}});
  EXPECT_NE(rvio::test_support::readFile(dir + "/radvio_nees.csv").find("\n1.234500001,1,2,\n"),
            std::string::npos)
      << "a NaN is an empty cell";
  const auto nees = readNeesCsv(dir + "/radvio_nees.csv");
  ASSERT_EQ(nees.size(), 2u);
  EXPECT_EQ(nees[0].att, 3.25);
  EXPECT_TRUE(std::isnan(nees[1].vel));

  std::ofstream(dir + "/bad_nees.csv") << "t,nees_pos,nees_att,nees_vel\n1,2,3,4\n1,2,x,4\n";
  try {
    readNeesCsv(dir + "/bad_nees.csv");
    FAIL() << "a malformed row was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_nees.csv:3: 'x' is not a number"), std::string::npos)
        << e.what();
  }
}
