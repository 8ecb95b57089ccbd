// Issue 6's end-to-end check on a short cut: the first 25 s of forest1 with the radar rotation
// prior perturbed by 80° about the radar y axis (test/data/scenarios/forest_prior80.yaml, key
// estimator.radar_rotation_prior_error_deg). radvio must converge to the true rotation within 2°.
// The full forest1 is the slow test radar_prior_forest1_test.
#include <gtest/gtest.h>

#include "support/extrinsic_error_csv.h"

namespace {

using namespace rvio::test_support;

TEST(RadarPrior, RadvioConvergesFromEightyDegreesOnAForestCut) {
  const PriorRun r =
      runRadvioPrior(std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/forest_prior80.yaml",
                     "forest_prior80",
                     std::string(RVIO_TEST_TMP_DIR) + "/radar_prior",
                     {"--no-figures"},
                     2.5);
  ASSERT_EQ(r.process.exit_code, 0) << r.process.output;
  EXPECT_NE(r.process.output.find("radvio  ok"), std::string::npos) << r.process.output;
  ASSERT_GT(r.rows.size(), 100u) << r.process.output;
  EXPECT_NEAR(r.rows.front().rotation_deg, 80.0, 0.5);  // it really starts 80° off
  EXPECT_GT(r.rows.back().t_s, 24.0);
  EXPECT_LT(r.rows.back().rotation_deg, 2.0);
  EXPECT_LT(rowAt(r.rows, r.rows.front().t_s + 10.0).rotation_deg, 5.0);  // and gets there fast
}

}  // namespace
