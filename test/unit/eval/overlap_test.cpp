// Real recordings: ground truth that starts later or ends earlier than the estimates (or has a
// gap) is scored on the overlap with AssociationOptions::overlap_only; what was left out is
// counted, written to metrics.json and read back, and the estimates are never lost. Without the
// option such a stamp stays an error (a simulated run's ground truth covers everything).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rvio/eval/association.h"
#include "rvio/eval/json_io.h"
#include "rvio/eval/run_folder.h"
#include "rvio/eval/run_metrics.h"
#include "support/files.h"

using namespace rvio;
using namespace rvio::eval;

namespace {

// Straight line along x at 1 m/s, one pose every 0.1 s for t in [from, to] seconds.
Trajectory line(double from_s, double to_s) {
  Trajectory t;
  for (int k = static_cast<int>(from_s * 10 + 0.5); k <= static_cast<int>(to_s * 10 + 0.5); ++k) {
    StampedPose p;
    p.t_ns = k * 100'000'000LL;
    p.p_IB_I = Eigen::Vector3d(k * 0.1, 0, 0);
    t.push_back(p);
  }
  return t;
}

AssociationOptions overlapOnly() {
  AssociationOptions o;
  o.max_gap_ns = 150'000'000;
  o.overlap_only = true;
  return o;
}

}  // namespace

TEST(Overlap, WithoutTheOptionAStampOutsideTheGroundTruthIsAnError) {
  AssociationOptions o;
  o.max_gap_ns = 150'000'000;
  EXPECT_THROW(associate(line(2, 8), line(0, 10), o), std::invalid_argument);
}

TEST(Overlap, StampsBeforeAndAfterTheGroundTruthAreLeftOutAndCounted) {
  const Association a = associate(line(2, 8), line(0, 10), overlapOnly());
  EXPECT_EQ(a.estimate.size(), 61u);  // 2.0 .. 8.0 s
  EXPECT_EQ(a.left_out.before, 20);
  EXPECT_EQ(a.left_out.after, 20);
  EXPECT_EQ(a.left_out.in_gaps, 0);
  EXPECT_NEAR(a.left_out.before_s, 2.0, 1e-9);
  EXPECT_NEAR(a.left_out.after_s, 2.0, 1e-9);
  EXPECT_EQ(a.estimate.front().t_ns, a.reference.front().t_ns);
}

TEST(Overlap, StampsInAGroundTruthGapAreLeftOut) {
  Trajectory gt = line(0, 3);
  const Trajectory late = line(5, 10);
  gt.insert(gt.end(), late.begin(), late.end());  // no ground truth in (3, 5) s
  const Association a = associate(gt, line(0, 10), overlapOnly());
  EXPECT_EQ(a.left_out.in_gaps, 19);
  EXPECT_EQ(a.left_out.before + a.left_out.after, 0);
  EXPECT_EQ(a.estimate.size(), 101u - 19u);
}

TEST(Overlap, ScoresTheOverlapAndSaysSoInMetricsJson) {
  EvaluationOptions o;
  o.association = overlapOnly();
  const ConfigurationMetrics m = evaluateConfiguration("rio", line(2, 8), line(0, 10), o);
  ASSERT_TRUE(m.ape_m);
  EXPECT_NEAR(*m.ape_m, 0.0, 1e-9);
  EXPECT_EQ(m.left_out.poses(), 40);
  RunMetrics run;
  run.scenario = "recording";
  run.configurations = {m};
  const RunMetrics back = runMetricsFromJson(toJson(run), "m.json");
  EXPECT_EQ(back.configurations.at(0).left_out.before, 20);
  EXPECT_EQ(back.configurations.at(0).left_out.after, 20);
  EXPECT_NEAR(back.configurations.at(0).left_out.after_s, 2.0, 1e-9);
  EXPECT_NE(dumpJson(toJson(run)).find("\"left_out\""), std::string::npos);
}

TEST(Overlap, AnEstimateEntirelyOutsideTheGroundTruthIsAFailedResultNotAnError) {
  EvaluationOptions o;
  o.association = overlapOnly();
  const ConfigurationMetrics m = evaluateConfiguration("rio", line(5, 8), line(0, 4), o);
  EXPECT_TRUE(m.failed);
  EXPECT_NE(m.failure_reason.find("no estimated pose within the ground truth (41 left out"),
            std::string::npos)
      << m.failure_reason;
}

TEST(Overlap, ARunFolderOfARecordingKeepsEveryEstimate) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/overlap_run";
  std::filesystem::remove_all(dir);
  RunOutput run;
  run.scenario = "recording";
  run.ground_truth = line(2, 8);
  run.overlap_only = true;
  ConfigurationOutput c;
  c.name = "rio";
  c.estimate = line(0, 10);
  run.configurations = {c};
  EvaluationOptions o;
  o.association.max_gap_ns = 150'000'000;
  const RunMetrics m = writeRunFolder(dir, run, o);
  EXPECT_EQ(m.configurations.at(0).left_out.poses(), 40);
  EXPECT_EQ(readTum(dir + "/rio.tum").size(), 101u);  // never lost
  EXPECT_EQ(readTum(dir + "/groundtruth_at_stamps/rio.tum").size(), 61u);
  EXPECT_EQ(readRunMetrics(dir + "/metrics.json").configurations.at(0).left_out.poses(), 40);
}

TEST(MetricsJsonBounds, NegativeOrNonFiniteFiguresAreRefusedNamingTheKey) {
  RunMetrics run;
  run.scenario = "s";
  ConfigurationMetrics c;
  c.name = "rio";
  c.ape_m = 1.0;
  run.configurations = {c};
  for (const char* key : {"ape_m", "rpe10_m", "drift_cm_per_m", "ms_per_image"}) {
    nlohmann::ordered_json j = toJson(run);
    j["configurations"]["rio"][key] = -1.0;
    try {
      runMetricsFromJson(j, "m.json");
      ADD_FAILURE() << key << " accepted";
    } catch (const JsonError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("m.json: 'configurations.rio.") + key +
                                           "' must be a finite number >= 0 (or null), got -1");
    }
  }
  nlohmann::ordered_json j = toJson(run);
  j["length_m"] = -5.0;
  EXPECT_THROW(runMetricsFromJson(j, "m.json"), JsonError);
  j = toJson(run);
  j["configurations"]["rio"]["rejected"] = {{"imu_duplicate", -3}};
  EXPECT_THROW(runMetricsFromJson(j, "m.json"), JsonError);
}
