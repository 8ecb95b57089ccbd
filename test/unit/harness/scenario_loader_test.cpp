// Tests for sim/src/harness/scenario_loader.cpp, the scenario files: the default loads and
// round-trips; every broken file in test/data/bad_scenarios gives the message its "# expect:" lines
// state, and `radvio sim` exits with 1 without crashing.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "rvio/sim/harness/scenario.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace rvio::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = RVIO_SOURCE_DIR;
using test_support::readFile;
using test_support::radvio;

TEST(Scenario, DefaultLoadsWithItsSettings) {
  const Scenario s = loadScenario((kSource / "scenarios/default.yaml").string());
  EXPECT_EQ(s.name, "default");
  EXPECT_EQ(s.scene.spec.type, "flat");
  EXPECT_EQ(s.trajectory.type, "figure_eight");
  EXPECT_EQ(s.sensors.imu.rate_hz, 200.0);
  EXPECT_EQ(s.sensors.imu.gyroscope_noise_density, 5.5e-5);
  EXPECT_EQ(s.duration_s, 60.0);
  EXPECT_EQ(s.stepNs(), 1'000'000);
}

class ScenarioFile : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioFile, EffectiveConfigLoadsBackToTheSameScenario) {
  const Scenario a = loadScenario((kSource / GetParam()).string());
  const std::string yaml = scenarioToYaml(a);
  const Scenario b = parseScenario(yaml, "effective.yaml");
  EXPECT_EQ(scenarioToYaml(b), yaml);
}

INSTANTIATE_TEST_SUITE_P(DefaultAndShort,
                         ScenarioFile,
                         ::testing::Values("scenarios/default.yaml",
                                           "test/data/scenarios/short.yaml"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return info.index == 0 ? "Default" : "Short";
                         });

TEST(Scenario, SceneFromAnMjcfFileBesideTheScenario) {
  const Scenario s = loadScenario((kSource / "test/data/scenarios/scene_file.yaml").string());
  const scenes::SceneXml xml = makeScene(s.scene);
  EXPECT_NE(xml.worldbody.find("box_a"), std::string::npos);
  EXPECT_EQ(xml.extent_m, 20.0);
  auto sim = makeSimulation(s);
  EXPECT_GE(mj_name2id(sim->world().model(), mjOBJ_GEOM, "box_b"), 0);
}

TEST(Scenario, AllProblemsOfAFileAreReportedAtOnce) {
  try {
    loadScenario((kSource / "test/data/bad_scenarios/many_problems.yaml").string());
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.issues().size(), 4u);
    for (const auto& i : e.issues()) EXPECT_GT(i.line, 0) << i.str();
  }
}

// Every bad scenario: `radvio sim` exits with 1 (no signal) and prints each expected text.
TEST(Scenario, BadScenariosGiveTheirMessageAndExitCode1) {
  ASSERT_TRUE(std::string(RVIO_RADVIO_EXE).size() > 0);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "test/data/bad_scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    std::vector<std::string> expected;
    std::istringstream lines(readFile(entry.path().string()));
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("# expect: ", 0) == 0) expected.push_back(line.substr(10));
    }
    ASSERT_FALSE(expected.empty()) << entry.path() << " states no expected message";
    const auto run = radvio(
        {"sim", entry.path().string(), "--out", std::string(RVIO_TEST_TMP_DIR) + "/bad_runs"});
    ASSERT_LT(run.exit_code, 128) << entry.path() << " crashed";
    EXPECT_EQ(run.exit_code, 1) << entry.path();
    const std::string& message = run.output;
    for (const auto& e : expected) {
      EXPECT_NE(message.find(e), std::string::npos)
          << entry.path().filename() << "\n  expected: " << e << "\n  got: " << message;
    }
    EXPECT_EQ(message.find("terminate"), std::string::npos) << message;
  }
  EXPECT_GE(files, 10);
}

TEST(Scenario, BadCommandLinesExitWith2) {
  const std::vector<std::vector<std::string>> bad = {
      {"sim"},
      {"sim", "a.yaml", "b.yaml"},
      {"sim", "scenarios/default.yaml", "--seed", "x"},
      {"sim", "scenarios/default.yaml", "--bogus"}};
  for (const auto& args : bad) {
    EXPECT_EQ(radvio(args).exit_code, 2) << args.back();
  }
  EXPECT_EQ(radvio({"sim", "no/such/file.yaml"}).exit_code, 1);
}

}  // namespace
}  // namespace rvio::sim
