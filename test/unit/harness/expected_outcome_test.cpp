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

}  // namespace
}  // namespace rvio::sim
