// The paper's ten scenario files: present, their expected outcomes valid and in the paper's
// pattern, their waypoint paths of SPEC §4's lengths (the polyline; the flown path is smooth).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>

#include "rvio/sim/harness/expected_outcome.h"
#include "rvio/sim/harness/scenario.h"
#include "rvio/sim/world/trajectory.h"

namespace rvio::sim {
namespace {

const std::string kDir = std::string(RVIO_SOURCE_DIR) + "/scenarios/";

double polylineLength(const std::string& file) {
  const YAML::Node wps = YAML::LoadFile(file)["trajectory"]["waypoints"];
  double length = 0;
  for (size_t i = 1; i < wps.size(); ++i) {
    Eigen::Vector3d a, b;
    for (int k = 0; k < 3; ++k) {
      a[k] = wps[i - 1][k].as<double>();
      b[k] = wps[i][k].as<double>();
    }
    length += (b - a).norm();
  }
  return length;
}

// A paper scenario file: its waypoint path's length bounds and the expected status of each
// configuration (the short scenarios are named after them).
struct PaperScenario {
  const char* name;
  double min_m, max_m;
  const char *rio, *vio, *radvio, *rrxio;
};

const PaperScenario kPaperScenarios[] = {
    {"forest1", 190, 213, "ok", "ok", "ok", "ok"},
    {"forest2", 190, 213, "ok", "ok", "ok", "ok"},
    {"forest3", 190, 213, "ok", "ok", "ok", "ok"},
    {"forest4", 190, 213, "ok", "ok", "ok", "ok"},
    {"indoor_dark1", 200, 220, "ok", "ok", "ok", "ok"},
    {"indoor_dark2", 195, 210, "ok", "failed", "ok", "failed"},
    {"indoor_fog1", 63, 67, "ok", "failed", "ok", "failed"},
    {"indoor_fog2", 63, 67, "ok", "failed", "ok", "failed"},
    {"field1", 1230, 1300, "failed", "ok", "ok", "ok"},
    {"field2", 1230, 1300, "failed", "ok", "ok", "ok"},
};

std::string paperName(const ::testing::TestParamInfo<PaperScenario>& info) {
  return info.param.name;
}

class PaperScenarioFile : public ::testing::TestWithParam<PaperScenario> {};

TEST_P(PaperScenarioFile, HasValidExpectations) {
  const PaperScenario& r = GetParam();
  const std::string file = kDir + r.name + ".yaml";
  SCOPED_TRACE(file);
  ExpectedOutcome e;
  ASSERT_NO_THROW(e = loadExpectedOutcome(file));
  EXPECT_EQ(e.configurations.at("rio").status, r.rio);
  EXPECT_EQ(e.configurations.at("vio").status, r.vio);
  EXPECT_EQ(e.configurations.at("radvio").status, r.radvio);
  EXPECT_EQ(e.configurations.at("rrxio").status, r.rrxio);
  EXPECT_TRUE(e.configurations.at("radvio").rpe10_max_m.has_value());  // finite everywhere
  const double length = polylineLength(file);
  EXPECT_GE(length, r.min_m);
  EXPECT_LE(length, r.max_m);
  EXPECT_EQ(YAML::LoadFile(file)["name"].as<std::string>(), r.name);
  Scenario scenario;  // the whole file through the scenario loader (scene built once)
  ASSERT_NO_THROW(scenario = loadScenario(file));
  EXPECT_EQ(scenario.expected.configurations.size(), 4u);
  EXPECT_TRUE(scenario.sensors.camera.has_value());
  EXPECT_TRUE(scenario.sensors.radar.enabled);
  const bool fog = std::string(r.name).rfind("indoor_fog", 0) == 0;
  EXPECT_EQ(e.drift_variant, fog ? "return_to_start" : "final");
  if (fog) {  // the loop ends where it started
    const YAML::Node w = YAML::LoadFile(file)["trajectory"]["waypoints"];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(w[0][k].as<double>(), w[w.size() - 1][k].as<double>());
  }
}

INSTANTIATE_TEST_SUITE_P(TenPaperScenarios,
                         PaperScenarioFile,
                         ::testing::ValuesIn(kPaperScenarios),
                         paperName);

TEST(ScenarioFiles, ConditionsReachTheSensors) {
  const Scenario dark1 = loadScenario(kDir + "indoor_dark1.yaml");
  const Scenario dark2 = loadScenario(kDir + "indoor_dark2.yaml");
  EXPECT_TRUE(dark1.sensors.camera->lighting.onboard.enabled);
  EXPECT_FALSE(dark2.sensors.camera->lighting.onboard.enabled);
  EXPECT_FALSE(dark2.sensors.camera->lighting.scene_lights);
  EXPECT_EQ(dark2.sensors.camera->lighting.ambient, 0.0);
  EXPECT_GT(loadScenario(kDir + "indoor_fog1.yaml").sensors.camera->fog.visibility_m, 0.0);
  EXPECT_FALSE(loadScenario(kDir + "forest1.yaml").sensors.camera->fog.enabled());
}

class FieldScenarioFile : public ::testing::TestWithParam<const char*> {};

TEST_P(FieldScenarioFile, ReachesBeyondTheDopplerLimit) {
  // the flown trajectory (the generator the simulator uses, sampled at 20 Hz), not the YAML's
  // nominal speed: its speed must pass the radar's Nyquist limit v_max (radial speeds beyond it
  // wrap), for most of the flight
  const std::string name = GetParam();
  const Scenario s = loadScenario(kDir + name + ".yaml");
  ASSERT_TRUE(s.sensors.radar.enabled);
  const double v_max = s.sensors.radar.params.v_max_mps;
  EXPECT_NEAR(v_max, 3.995, 1e-9);  // the paper's chirp table
  const auto trajectory = makeTrajectory(s.trajectory);
  double max_speed = 0;
  int samples = 0, beyond = 0;
  for (TimeNs t = 0; t <= trajectory->durationNs(); t += kNsPerSecond / 20) {
    const double speed = trajectory->at(t).v_I.norm();
    max_speed = std::max(max_speed, speed);
    ++samples;
    if (speed > v_max) ++beyond;
  }
  EXPECT_GT(max_speed, 2.5 * v_max) << max_speed;  // ~11 m/s against ±4 m/s
  EXPECT_GT(beyond, samples / 2) << beyond << " of " << samples;
}

INSTANTIATE_TEST_SUITE_P(Field,
                         FieldScenarioFile,
                         ::testing::Values("field1", "field2"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace rvio::sim

namespace rvio::sim {
namespace {

// scenarios/short/: the ten sequences cut down for the ctest scenario tests
// (test/scenario/short_scenarios_test.cpp): same scene and conditions, 20-60 s of flight, and an
// expected outcome that can fail (every configuration ok with bounds, or failed).
class ShortScenarioFile : public ::testing::TestWithParam<PaperScenario> {};

TEST_P(ShortScenarioFile, HasTheSceneAndConditionsOfItsSequence) {
  const char* paper = GetParam().name;
  const std::string name = std::string(paper) + "_short";
  const std::string file = kDir + "short/" + name + ".yaml";
  SCOPED_TRACE(file);
  Scenario s;
  ASSERT_NO_THROW(s = loadScenario(file));
  EXPECT_EQ(s.name, name);
  const YAML::Node full = YAML::LoadFile(kDir + paper + ".yaml"), cut = YAML::LoadFile(file);
  for (const char* key : {"scene", "sensors", "seed"}) {
    EXPECT_EQ(YAML::Dump(cut[key]), YAML::Dump(full[key])) << key;
  }
  const auto trajectory = makeTrajectory(s.trajectory);
  const double flight_s = nsToSeconds(flightDurationNs(s, *trajectory));
  EXPECT_GE(flight_s, 20.0);
  EXPECT_LE(flight_s, 60.0);
  double max_speed = 0;
  for (TimeNs t = 0; t < trajectory->durationNs(); t += kNsPerSecond / 20) {
    max_speed = std::max(max_speed, trajectory->at(t).v_I.norm());
  }
  const std::string p(paper);
  if (p.rfind("field", 0) == 0) {
    EXPECT_GT(max_speed, 8.0);  // past the ±4 m/s Doppler limit
  }
  const bool fog = p.rfind("indoor_fog", 0) == 0;
  if (fog) {  // still a loop that returns to its start
    const Eigen::Vector3d start = trajectory->at(0).p_I;
    EXPECT_LT((trajectory->at(trajectory->durationNs()).p_I - start).norm(), 1e-6);
  }
  EXPECT_EQ(s.expected.drift_variant, fog ? "return_to_start" : "final");
  ASSERT_EQ(s.expected.configurations.size(), 4u);
  for (const auto& [config, e] : s.expected.configurations) {
    SCOPED_TRACE(config);
    EXPECT_TRUE(e.status == "ok" || e.status == "failed") << e.status;
    if (e.status == "ok") {
      EXPECT_TRUE(e.ape_max_m && e.rpe10_max_m &&
                  (e.drift_max_cm_per_m || e.return_to_start_max_cm_per_m));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TenShortScenarios,
                         ShortScenarioFile,
                         ::testing::ValuesIn(kPaperScenarios),
                         paperName);

}  // namespace
}  // namespace rvio::sim
