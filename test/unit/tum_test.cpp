#include <gtest/gtest.h>

#include <fstream>

#include "rvio/eval/trajectory.h"

using namespace rvio::eval;

TEST(Tum, RoundTrip) {
  Trajectory t;
  for (int i = 0; i < 5; ++i) {
    StampedPose p;
    p.t_ns = 1'000'000'000LL * i + 123456789;
    p.p_IB_I = Eigen::Vector3d(i * 0.5, -i, 2.0 + i * 1e-6);
    p.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    t.push_back(p);
  }
  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/roundtrip.tum";
  writeTum(path, t);
  const Trajectory r = readTum(path);
  ASSERT_EQ(r.size(), t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(r[i].t_ns, t[i].t_ns);
    EXPECT_LT((r[i].p_IB_I - t[i].p_IB_I).norm(), 1e-8);
    EXPECT_LT(r[i].q_IB.angularDistance(t[i].q_IB), 1e-8);
  }
}

TEST(Tum, MalformedRowNamesLine) {
  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/bad.tum";
  std::ofstream(path) << "# header\n0.0 0 0 0 0 0 0 1\n0.1 0 0 0 0 0 1\n";
  try {
    readTum(path);
    FAIL() << "accepted a 7-column row";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.tum:3"), std::string::npos) << e.what();
  }
}
