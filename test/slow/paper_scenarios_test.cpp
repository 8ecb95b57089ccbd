// The paper's ten sequences at full length, each held to the expected outcome in its file
// (`radvio run --check`): who fails where, and the bounds on the metrics of those that work.
// Label `slow` (minutes per scenario): ctest --preset all.
#include <gtest/gtest.h>

#include <filesystem>

#include "rvio/process/process.h"

namespace {

class PaperScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperScenario, MeetsItsExpectedOutcome) {
  const std::string file = std::string(RVIO_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml";
  const std::string out = std::string(RVIO_TEST_TMP_DIR) + "/paper_scenarios";
  std::filesystem::create_directories(out);
  const rvio::process::ProcessResult r = rvio::process::runProcess(
      {RVIO_RADVIO_EXE, "run", file, "--out", out, "--check", "--no-figures", "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.output;  // 3: an expectation not met (listed in the output)
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenario,
                         ::testing::Values("forest1", "forest2", "forest3", "forest4",
                                           "indoor_dark1", "indoor_dark2", "indoor_fog1",
                                           "indoor_fog2", "field1", "field2"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
