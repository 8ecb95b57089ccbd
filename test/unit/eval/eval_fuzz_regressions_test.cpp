// Tests for the TUM and metrics.json readers on every input a fuzz target once failed on
// (test/data/fuzz_regressions/<target>/, fuzz/inputs/eval_input.h).
#include <gtest/gtest.h>

#include "../../fuzz/inputs/eval_input.h"
#include "support/fuzz_regressions.h"

using rvio::test_support::fuzzRegressionInputs;
using rvio::test_support::readFile;

TEST(FuzzRegressions, Tum) {
  const auto inputs = fuzzRegressionInputs("tum");
  ASSERT_FALSE(inputs.empty());
  for (const std::string& path : inputs) {
    SCOPED_TRACE(path);
    EXPECT_NO_THROW(rvio::fuzz::tumInput(readFile(path)));
  }
}

TEST(FuzzRegressions, MetricsJson) {
  for (const std::string& path : fuzzRegressionInputs("metrics_json")) {
    SCOPED_TRACE(path);
    EXPECT_NO_THROW(rvio::fuzz::metricsJsonInput(readFile(path)));
  }
}
