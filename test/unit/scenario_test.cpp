// Scenario files: the default loads and round-trips; every broken file in test/data/bad_scenarios
// gives the message its "# expect:" lines state, and `radvio sim` exits with 1 without crashing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rvio/sim/scenario.h"

namespace rvio::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = RVIO_SOURCE_DIR;

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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

TEST(Scenario, EffectiveConfigLoadsBackToTheSameScenario) {
  for (const char* file : {"scenarios/default.yaml", "test/data/scenarios/short.yaml"}) {
    const Scenario a = loadScenario((kSource / file).string());
    const std::string yaml = scenarioToYaml(a);
    const Scenario b = parseScenario(yaml, "effective.yaml");
    EXPECT_EQ(scenarioToYaml(b), yaml) << file;
  }
}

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
    std::istringstream lines(readFile(entry.path()));
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("# expect: ", 0) == 0) expected.push_back(line.substr(10));
    }
    ASSERT_FALSE(expected.empty()) << entry.path() << " states no expected message";
    const fs::path err = fs::path(RVIO_TEST_TMP_DIR) / (entry.path().stem().string() + ".err");
    const std::string cmd = std::string(RVIO_RADVIO_EXE) + " sim " + entry.path().string() +
                            " --out " + RVIO_TEST_TMP_DIR + "/bad_runs 2> " + err.string();
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << entry.path() << " crashed";
    EXPECT_EQ(WEXITSTATUS(status), 1) << entry.path();
    const std::string message = readFile(err);
    for (const auto& e : expected) {
      EXPECT_NE(message.find(e), std::string::npos)
          << entry.path().filename() << "\n  expected: " << e << "\n  got: " << message;
    }
    EXPECT_EQ(message.find("terminate"), std::string::npos) << message;
  }
  EXPECT_GE(files, 10);
}

TEST(Scenario, BadCommandLinesExitWith2) {
  const std::string exe = RVIO_RADVIO_EXE;
  const std::string quiet = " > /dev/null 2>&1";
  for (const std::string args : {"sim", "sim a.yaml b.yaml", "sim scenarios/default.yaml --seed x",
                                 "sim scenarios/default.yaml --bogus"}) {
    const int status = std::system((exe + " " + args + quiet).c_str());
    ASSERT_TRUE(WIFEXITED(status)) << args;
    EXPECT_EQ(WEXITSTATUS(status), 2) << args;
  }
  const int status = std::system((exe + " sim no/such/file.yaml" + quiet).c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
}

}  // namespace
}  // namespace rvio::sim
