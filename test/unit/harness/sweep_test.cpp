// Sweep variants (rvio/sim/sweep.h): a value set at a key path, validated by the scenario loader,
// every bad path or value named with what is allowed; the predefined sweeps are valid; the table
// from run folders.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rvio/eval/run_metrics.h"
#include "rvio/sim/harness/scenario.h"
#include "rvio/sim/harness/sweep.h"
#include "support/files.h"

namespace {

using namespace rvio;
using namespace rvio::sim;
namespace fs = std::filesystem;

const std::string kSource = RVIO_SOURCE_DIR;
const std::string kShort = kSource + "/test/data/scenarios/pipeline_short.yaml";

SweepSpec spec(const std::string& parameter, std::vector<std::string> values,
               const std::string& base = kShort) {
  SweepSpec s;
  s.base_file = base;
  s.parameter = parameter;
  s.values = std::move(values);
  return s;
}

std::string sweepError(const SweepSpec& s) {
  try {
    makeSweepVariants(s);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

Scenario load(const SweepVariant& v) { return parseScenario(v.yaml, v.name + ".yaml", "."); }

TEST(Sweep, ValuesAndSettingsLists) {
  EXPECT_EQ(splitSweepValues("2,4,6"), (std::vector<std::string>{"2", "4", "6"}));
  EXPECT_EQ(splitSweepValues("off"), (std::vector<std::string>{"off"}));
  for (const char* bad : {"", "2,,4", "2,4,", "2,2"}) {
    EXPECT_THROW(splitSweepValues(bad), SweepError) << bad;
  }
  const auto set = splitSweepSettings("a.b=1,c.d=off");
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[1], (std::pair<std::string, std::string>{"c.d", "off"}));
  for (const char* bad : {"a.b", "=1", "a.b=", "a=1,,b=2"}) {
    EXPECT_THROW(splitSweepSettings(bad), SweepError) << bad;
  }
}

TEST(Sweep, VariantsSetTheValueCropAndRename) {
  SweepSpec s = spec("trajectory.speed_mps", {"2", "4.5"});
  s.duration_s = 3.0;
  const auto variants = makeSweepVariants(s);
  ASSERT_EQ(variants.size(), 2u);
  EXPECT_EQ(sweepName(s), "pipeline_short_speed_mps");
  EXPECT_EQ(variants[1].name, "pipeline_short_speed_mps_4.5");
  EXPECT_EQ(variants[1].value, "4.5");
  const Scenario a = load(variants[0]), b = load(variants[1]);
  EXPECT_DOUBLE_EQ(a.trajectory.speed_mps, 2.0);
  EXPECT_DOUBLE_EQ(b.trajectory.speed_mps, 4.5);
  EXPECT_DOUBLE_EQ(b.duration_s, 3.0);
  EXPECT_EQ(b.name, variants[1].name);
  EXPECT_TRUE(b.expected.empty());  // the base's expected: is for the whole flight
  EXPECT_FALSE(loadScenario(kShort).expected.empty());
  // everything else is the base's
  const Scenario base = loadScenario(kShort);
  EXPECT_EQ(b.trajectory.waypoints.size(), base.trajectory.waypoints.size());
  EXPECT_EQ(b.sensors.camera->width, base.sensors.camera->width);
  EXPECT_EQ(b.seed, base.seed);
}

TEST(Sweep, MissingSectionsAreCreatedAndFixedSettingsApplied) {
  SweepSpec s = spec("sensors.camera.fog.visibility_m", {"0", "2"});
  s.fixed = {{"sensors.camera.lighting.sky", "0.3"}, {"scene.params.trees", "20"}};
  s.name = "fog";
  const auto variants = makeSweepVariants(s);
  ASSERT_EQ(variants.size(), 2u);
  EXPECT_EQ(variants[0].name, "fog_0");
  const Scenario fog = load(variants[1]);
  EXPECT_DOUBLE_EQ(fog.sensors.camera->fog.visibility_m, 2.0);
  EXPECT_DOUBLE_EQ(fog.sensors.camera->lighting.sky, 0.3);
  EXPECT_EQ(fog.scene.spec.params.at("trees"), 20.0);
  EXPECT_EQ(fog.sensors.camera->width, 240);  // the base's camera map kept, fog added to it
}

TEST(Sweep, RelativeSceneFilesStayFound) {
  const auto variants =
      makeSweepVariants(spec("duration_s", {"0.5"}, kSource + "/test/data/scenarios/scene_file.yaml"));
  ASSERT_EQ(variants.size(), 1u);
  // the variant is written elsewhere: its scene file is absolute
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/sweep_scene_file";
  fs::create_directories(dir);
  const std::string file = dir + "/v.yaml";
  std::ofstream(file) << variants[0].yaml;
  const Scenario s = loadScenario(file);
  EXPECT_TRUE(fs::path(s.scene.file).is_absolute()) << s.scene.file;
  EXPECT_TRUE(fs::exists(s.scene.file));
}

TEST(Sweep, BadPathsAndValuesSayWhichKeyAndWhatIsAllowed) {
  const auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  std::string e = sweepError(spec("trajectory.sped_mps", {"2", "4"}));
  EXPECT_TRUE(has(e, "'trajectory.sped_mps' is not a known key; allowed here:")) << e;
  EXPECT_TRUE(has(e, "speed_mps")) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "said once, not per value: " << e;
  e = sweepError(spec("trajectory.speed_mps", {"2", "400", "fast"}));
  EXPECT_TRUE(has(e, "trajectory.speed_mps=400: 'trajectory.speed_mps' must be a number in "
                     "[0.01, 30], got 400")) << e;
  EXPECT_TRUE(has(e, "trajectory.speed_mps=fast: 'trajectory.speed_mps' expected a number")) << e;
  EXPECT_FALSE(has(e, "speed_mps=2:")) << e;
  e = sweepError(spec("sensors.camera", {"2"}));
  EXPECT_TRUE(has(e, "'sensors.camera' is a section; a sweep sets one value, e.g. one of its "
                     "keys: width, height")) << e;
  e = sweepError(spec("trajectory.speed_mps.x", {"2"}));
  EXPECT_TRUE(has(e, "'trajectory.speed_mps' is the value '3.0', not a section")) << e;
  e = sweepError(spec("trajectory..speed", {"2"}));
  EXPECT_TRUE(has(e, "is not a dotted key path")) << e;
  e = sweepError(spec("trajectory.speed_mps", {"[1, 2]"}));
  EXPECT_TRUE(has(e, "must be a single value")) << e;
  e = sweepError(spec("scene.params.trees", {"-5"}));
  EXPECT_TRUE(has(e, "scene.params.trees=-5:")) << e;
  e = sweepError(spec("sensors.camera.lighting.sky", {"a b", "a_b"}));
  EXPECT_TRUE(has(e, "gives the same run name as another")) << e;
  SweepSpec fixed = spec("trajectory.speed_mps", {"2"});
  fixed.fixed = {{"trajectory.bogus", "1"}};
  e = sweepError(fixed);
  EXPECT_TRUE(has(e, "'trajectory.bogus' is not a known key")) << e;
  // a broken base is the loader's error, naming its file
  try {
    makeSweepVariants(spec("seed", {"1"}, kSource + "/test/data/bad_scenarios/unknown_key.yaml"));
    ADD_FAILURE() << "no error for a broken base";
  } catch (const config::ConfigError& err) {
    EXPECT_TRUE(has(err.what(), "unknown_key.yaml")) << err.what();
  }
}

// Once a stack overflow in std::regex (SIGSEGV): a key path or value of 100 000 characters.
TEST(Sweep, HugeKeyPathsAndValuesAreRefusedWithTheirLimit) {
  const std::string huge(100'000, 'a');
  std::string e = sweepError(spec(huge, {"2"}));
  EXPECT_NE(e.find("a key path or value has at most 256 characters"), std::string::npos) << e;
  EXPECT_LT(e.size(), 300u) << "the text itself is not echoed";
  e = sweepError(spec("trajectory.speed_mps", {huge}));
  EXPECT_NE(e.find("at most 256 characters"), std::string::npos) << e;
  try {
    splitSweepValues("2," + huge);
    ADD_FAILURE() << "accepted";
  } catch (const SweepError& err) {
    EXPECT_NE(std::string(err.what()).find("(100000 characters)' is longer than 256"),
              std::string::npos) << err.what();
  }
  EXPECT_THROW(splitSweepValues(huge + ",,"), SweepError);
}

class PredefinedSweep : public ::testing::TestWithParam<const char*> {};

TEST_P(PredefinedSweep, IsValid) {
  SweepSpec s = sweepPreset(GetParam()).spec;
  s.base_file = kSource + "/" + s.base_file;
  std::vector<SweepVariant> variants;
  ASSERT_NO_THROW(variants = makeSweepVariants(s));
  EXPECT_GE(variants.size(), 5u);
  EXPECT_LE(*s.duration_s, 60.0) << "sweep points are short flights";
}

INSTANTIATE_TEST_SUITE_P(Presets,
                         PredefinedSweep,
                         ::testing::Values("speed", "reflectivity", "fog", "darkness"),
                         [](const auto& info) { return std::string(info.param); });

TEST(Sweep, PresetsAreFoundByNameAndTheSpeedSweepCrossesTheDopplerLimit) {
  ASSERT_GE(sweepPresets().size(), 4u);
  EXPECT_THROW(sweepPreset("nope"), SweepError);
  // the speed sweep crosses the radar's Doppler limit
  const auto& speeds = sweepPreset("speed").spec.values;
  EXPECT_LT(std::stod(speeds.front()), 4.0);
  EXPECT_GT(std::stod(speeds.back()), 8.0);
}

TEST(Sweep, TableFromRunFolders) {
  const std::string runs = std::string(RVIO_TEST_TMP_DIR) + "/sweep_table/runs";
  fs::remove_all(runs);
  SweepSpec s = spec("trajectory.speed_mps", {"2", "4", "6"});
  s.name = "t";
  const auto variants = makeSweepVariants(s);
  // value 2: both ok; value 4: rio failed; value 6: no run folder
  for (int i = 0; i < 2; ++i) {
    eval::RunMetrics m;
    m.scenario = variants[i].name;
    eval::ConfigurationMetrics rio, vio;
    rio.name = "rio";
    rio.ape_m = 0.5 + i;
    rio.drift_cm_per_m = 1.0;
    rio.failed = i == 1;
    rio.failure_reason = i == 1 ? "diverged: position error" : "";
    vio.name = "vio";
    vio.ape_m = 0.25;
    m.configurations = {rio, vio};
    fs::create_directories(runs + "/" + variants[i].name);
    eval::writeRunMetrics(runs + "/" + variants[i].name + "/metrics.json", m);
    std::ofstream(runs + "/" + variants[i].name + "/rio_updates.csv")
        << "t,radar_points,doppler_inliers,speed\n0.1,10,8,2\n0.2,20,4,2\n";
  }
  const auto points = collectSweepPoints(variants, runs, {"rio", "vio"});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].status, "ok");
  EXPECT_DOUBLE_EQ(*points[0].radar_points_per_scan, 15.0);
  EXPECT_DOUBLE_EQ(*points[0].radar_inliers_per_scan, 6.0);
  EXPECT_FALSE(points[1].radar_inliers_per_scan);  // vio: no radar updates
  EXPECT_EQ(points[2].status, "failed");
  EXPECT_EQ(points[4].status, "no result");

  const std::string out = std::string(RVIO_TEST_TMP_DIR) + "/sweep_table";
  const SweepTable t = writeSweepTable(s, points, {"rio", "vio"}, out);
  EXPECT_EQ(test_support::readFile(out + "/sweep.csv"), t.csv);
  EXPECT_EQ(test_support::readFile(out + "/sweep.md"), t.markdown);
  EXPECT_EQ(t.csv.substr(0, t.csv.find('\n')),
            "value,configuration,status,ape_m,rpe10_m,drift_cm_per_m,radar_points_per_scan,"
            "radar_inliers_per_scan,reason");
  EXPECT_NE(t.csv.find("\n2,rio,ok,0.5,,1,15,6,\n"), std::string::npos) << t.csv;
  EXPECT_NE(t.csv.find("\n4,rio,failed,1.5,,1,15,6,diverged: position error\n"),
            std::string::npos) << t.csv;
  EXPECT_NE(t.csv.find("\n6,vio,no result,"), std::string::npos) << t.csv;
  EXPECT_NE(t.markdown.find("| 2 | 0.500 | 0.250 |"), std::string::npos) << t.markdown;
  EXPECT_NE(t.markdown.find("| 4 | × (1.500) | 0.250 |"), std::string::npos) << t.markdown;
  EXPECT_NE(t.markdown.find("| 6 | ? | ? |"), std::string::npos) << t.markdown;
  EXPECT_NE(t.markdown.find("trajectory.speed_mps = 4, rio: failed (diverged: position error)"),
            std::string::npos) << t.markdown;
}

}  // namespace
