// The `expected:` section of scenario files: reading with validation and checking run metrics.
#include <gtest/gtest.h>

#include "rvio/sim/harness/expected_outcome.h"

namespace rvio::sim {
namespace {

ExpectedOutcome parse(const std::string& text) {
  config::Diagnostics diag("test.yaml");
  const YAML::Node root = config::parseYamlString(text, diag);
  config::MapReader top(root, "", diag);
  config::MapReader section = top.map("expected");
  ExpectedOutcome out;
  readExpectedOutcome(section, out);
  diag.throwIfAny();
  return out;
}

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExpectedOutcome, ReadsStatusAndBounds) {
  const ExpectedOutcome e = parse(
      "expected:\n"
      "  drift_variant: return_to_start\n"
      "  rio: {status: failed}\n"
      "  radvio: {status: ok, ape_max_m: 3, rpe10_max_m: 1.5, drift_max_cm_per_m: 2}\n"
      "  vio: {status: any}\n");
  ASSERT_EQ(e.configurations.size(), 3u);
  EXPECT_EQ(e.drift_variant, "return_to_start");
  EXPECT_EQ(parse("expected: {rio: {status: ok}}").drift_variant, "final");
  EXPECT_EQ(e.configurations.at("rio").status, "failed");
  EXPECT_EQ(*e.configurations.at("radvio").rpe10_max_m, 1.5);
  EXPECT_FALSE(e.configurations.at("radvio").return_to_start_max_cm_per_m);
  EXPECT_TRUE(parse("name: x\n").empty());
}

TEST(ExpectedOutcome, BadSectionsNameLineAndKey) {
  EXPECT_NE(errorOf("expected:\n  foo: {status: ok}\n").find("test.yaml:2:8: 'expected.foo' is not a configuration"),
            std::string::npos)
      << errorOf("expected:\n  foo: {status: ok}\n");
  EXPECT_NE(errorOf("expected:\n  rio: {status: maybe}\n").find("expected.rio.status"),
            std::string::npos);
  EXPECT_NE(errorOf("expected:\n  rio: {ape_max_m: 1}\n").find("'expected.rio.status' is required"),
            std::string::npos);
  EXPECT_NE(errorOf("expected:\n  rio: {status: failed, ape_max_m: 1}\n").find("needs status ok"),
            std::string::npos);
  EXPECT_NE(errorOf("expected:\n  rio: {status: ok, rpe10_max_m: -1}\n").find("rpe10_max_m"),
            std::string::npos);
  EXPECT_NE(errorOf("expected:\n  rio: {status: ok, speed: 1}\n").find("not a known key"),
            std::string::npos);
  EXPECT_NE(errorOf("expected: [1, 2]\n").find("must be a map"), std::string::npos);
}

TEST(ExpectedOutcome, ChecksMetrics) {
  const ExpectedOutcome e = parse(
      "expected:\n"
      "  rio: {status: failed}\n"
      "  vio: {status: ok}\n"
      "  radvio: {status: ok, rpe10_max_m: 1.0, drift_max_cm_per_m: 2}\n"
      "  rrxio: {status: ok}\n");
  eval::RunMetrics m;
  eval::ConfigurationMetrics rio, vio, radvio;
  rio.name = "rio";
  rio.failed = true;
  vio.name = "vio";
  vio.failed = true;
  vio.failure_reason = "NaN";
  radvio.name = "radvio";
  radvio.rpe10_m = 1.25;
  radvio.drift_cm_per_m = 1.0;
  m.configurations = {rio, vio, radvio};
  const auto problems = checkExpectedOutcome(e, m);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0], "radvio: RPE10 1.250 m > 1.000 m");
  EXPECT_EQ(problems[1], "rrxio: expected ok but it was not run");
  EXPECT_EQ(problems[2], "vio: expected to work, but it failed: NaN");
  m.configurations[0].failed = false;
  EXPECT_EQ(checkExpectedOutcome(e, m).size(), 4u);  // rio worked though expected to fail
}

TEST(ExpectedOutcome, ReadsCampaignBoundsWithoutStatus) {
  const ExpectedOutcome e = parse(
      "expected:\n"
      "  vio: {failure_rate_min: 0.8}\n"
      "  radvio: {failure_rate_max: 0, ape_mean_max_m: 0.4, rpe10_p90_max_m: 0.2}\n"
      "  rio: {status: ok, drift_median_max_cm_per_m: 3, return_to_start_p95_max_cm_per_m: 4}\n");
  EXPECT_EQ(e.configurations.at("vio").status, "any");
  EXPECT_EQ(*e.configurations.at("vio").failure_rate_min, 0.8);
  const ConfigurationExpectation& radvio = e.configurations.at("radvio");
  EXPECT_EQ(*radvio.failure_rate_max, 0.0);
  ASSERT_EQ(radvio.statistic_bounds.size(), 2u);
  EXPECT_EQ(radvio.statistic_bounds[0].metric, "ape_m");
  EXPECT_EQ(radvio.statistic_bounds[0].statistic, "mean");
  EXPECT_EQ(radvio.statistic_bounds[0].max, 0.4);
  EXPECT_EQ(radvio.statistic_bounds[1].key, "rpe10_p90_max_m");
  const ConfigurationExpectation& rio = e.configurations.at("rio");
  ASSERT_EQ(rio.statistic_bounds.size(), 2u);
  EXPECT_EQ(rio.statistic_bounds[0].metric, "drift_cm_per_m");
  EXPECT_EQ(rio.statistic_bounds[1].metric, "return_to_start_cm_per_m");
  EXPECT_EQ(rio.statistic_bounds[1].statistic, "p95");
}

TEST(ExpectedOutcome, RefusesCampaignBoundsNoCampaignCanMeet) {
  const auto refused = [](const std::string& entry, const std::string& message) {
    const std::string error = errorOf("expected:\n  vio: " + entry + "\n");
    EXPECT_NE(error.find(message), std::string::npos) << entry << ": " << error;
  };
  refused("{failure_rate_min: 1.5}", "'expected.vio.failure_rate_min'");
  refused("{failure_rate_min: 0.8, failure_rate_max: 0.5}", "is above failure_rate_max");
  refused("{status: ok, failure_rate_min: 0.2}", "contradicts status ok");
  refused("{status: failed, failure_rate_max: 0.5}", "contradicts status failed");
  refused("{status: failed, ape_mean_max_m: 1}", "contradicts status failed");
  refused("{failure_rate_min: 1, ape_mean_max_m: 1}", "leaves none");
  refused("{ape_mean_max_m: -1}", "'expected.vio.ape_mean_max_m'");
  refused("{ape_p50_max_m: 1}", "not a known key");
  refused("{failure_rate_max: 0.5, ape_max_m: 1}", "needs status ok");
}

// A campaign of forest1 over four seeds (runs 0..3; run 3's vio missing): radvio APE 0.1 0.2 0.3
// 0.6, vio failed on runs 0 and 1.
eval::CampaignResults forestCampaign() {
  std::vector<eval::CampaignRow> rows;
  const double ape[] = {0.1, 0.2, 0.3, 0.6};
  for (int i = 0; i < 4; ++i) {
    for (const char* name : {"vio", "radvio"}) {
      eval::CampaignRow r;
      r.index = i;
      r.scenario = "forest1";
      r.seed = 100 + static_cast<uint64_t>(i);
      r.configuration = name;
      r.status = "ok";
      r.ape_m = ape[i];
      r.rpe10_m = ape[i] / 2;
      if (r.configuration == "vio" && i < 2) {
        r.status = "failed";
        r.reason = "lost track";
      }
      if (r.configuration == "vio" && i == 3) r.status = "missing";
      rows.push_back(r);
    }
  }
  return eval::campaignFromRows(rows);
}

TEST(CampaignExpectations, HoldWhenTheDistributionIsWithinItsBounds) {
  // radvio: mean 0.3, p90 at position 2.7 of 0.1 0.2 0.3 0.6: 0.3 + 0.7·0.3 = 0.51;
  // vio: 2 of 3 completed runs failed
  const ExpectedOutcome e = parse(
      "expected:\n"
      "  vio: {failure_rate_min: 0.6}\n"
      "  radvio: {status: ok, failure_rate_max: 0, ape_mean_max_m: 0.31, ape_p90_max_m: 0.52}\n");
  const auto problems = checkCampaignExpectations(forestCampaign(), {{"forest1", e}});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "forest1: vio: 1 of 4 runs missing");
  EXPECT_TRUE(checkCampaignExpectations(forestCampaign(), {{"forest2", e}}).empty());
}

TEST(CampaignExpectations, NameEachViolation) {
  const ExpectedOutcome e = parse(
      "expected:\n"
      "  vio: {status: ok, failure_rate_max: 0.5}\n"
      "  radvio: {ape_mean_max_m: 0.25, ape_p90_max_m: 0.5, rpe10_median_max_m: 0.2}\n"
      "  rrxio: {failure_rate_max: 0}\n");
  const auto problems = checkCampaignExpectations(forestCampaign(), {{"forest1", e}});
  ASSERT_EQ(problems.size(), 7u);
  EXPECT_EQ(problems[0], "forest1: radvio: APE mean 0.300 m > 0.250 m over 4 runs");
  EXPECT_EQ(problems[1], "forest1: radvio: APE p90 0.510 m > 0.500 m over 4 runs");
  EXPECT_EQ(problems[2], "forest1: rrxio: expected any but it is not in the campaign");
  EXPECT_EQ(problems[3], "forest1: vio: 1 of 4 runs missing");
  EXPECT_EQ(problems[4], "forest1: vio: failure rate 2/3 = 0.67 > 0.50");
  EXPECT_EQ(problems[5], "forest1: vio: seed 100 (run 0): expected to work, but it failed: lost track");
  EXPECT_EQ(problems[6], "forest1: vio: seed 101 (run 1): expected to work, but it failed: lost track");
}

}  // namespace
}  // namespace rvio::sim
