// Issue 6's end-to-end check at full length (the paper's Fig. of radar extrinsic estimation):
// forest1 with the radar rotation prior perturbed by 80° about the radar y axis
// (`radvio run --radar-prior-error-deg 0,80,0`); radvio converges to the true rotation within 2°
// and stays there, and the run is still scored ok (forest1 radvio, 80° off: APE 4.0 m, RPE10 2.15 m
// against 3.6 / 1.6 m with the true prior, from the first seconds of flight with the wrong prior).
#include <gtest/gtest.h>

#include "support/extrinsic_error_csv.h"

namespace {

using namespace rvio::test_support;

TEST(RadarPriorForest1, RadvioConvergesFromEightyDegreesAndStays) {
  const PriorRun r = runRadvioPrior(std::string(RVIO_SOURCE_DIR) + "/scenarios/forest1.yaml",
                                    "forest1",
                                    std::string(RVIO_TEST_TMP_DIR) + "/radar_prior_f1",
                                    {"--radar-prior-error-deg", "0,80,0", "--no-figures"},
                                    5.0);
  ASSERT_EQ(r.process.exit_code, 0) << r.process.output;
  EXPECT_NE(r.process.output.find("radvio  ok"), std::string::npos) << r.process.output;
  ASSERT_GT(r.rows.size(), 300u) << r.process.output;
  EXPECT_NEAR(r.rows.front().rotation_deg, 80.0, 0.5);
  for (const ExtrinsicErrorRow& row : r.rows) {
    if (row.t_s > r.rows.front().t_s + 30.0) {
      EXPECT_LT(row.rotation_deg, 2.0) << "t " << row.t_s;
    }
  }
  EXPECT_LT(r.rows.back().rotation_deg, 2.0);
}

}  // namespace
