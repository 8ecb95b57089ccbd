// Tests for harness/campaign_spec.cpp, campaign_plan.cpp and campaign_runner.cpp: every bad
// campaign file refused with its line and key, the run list and its Monte Carlo draws, resume
// (complete runs skipped, incomplete ones re-flown) and the lock. The runner is driven by a stand-in
// program that writes a run folder instead of flying.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "rvio/config/yaml_config.h"
#include "rvio/core/random.h"
#include "rvio/process/process.h"
#include "rvio/sensors/imu/imu_model.h"
#include "rvio/sim/harness/campaign.h"
#include "rvio/sim/harness/scenario.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using rvio::test_support::readFile;
using namespace rvio::sim;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/campaign_test";
const std::string kScenarios = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios";

void writeFile(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

// The message of the ConfigError that parsing `yaml` throws ("" if it does not throw).
std::string refusal(const std::string& yaml) {
  try {
    parseCampaignSpec(yaml, "bad.yaml", kScenarios);
  } catch (const rvio::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

struct BadCampaign {
  const char* name;
  const char* yaml;
  const char* message;  ///< part of the message, which also names bad.yaml and the line
};

class CampaignFileRefused : public ::testing::TestWithParam<BadCampaign> {};

TEST_P(CampaignFileRefused, NamesFileLineAndKey) {
  const std::string what = refusal(GetParam().yaml);
  EXPECT_NE(what.find(GetParam().message), std::string::npos) << what;
  EXPECT_NE(what.find("bad.yaml:"), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Campaign, CampaignFileRefused,
    ::testing::Values(
        BadCampaign{"UnknownKey", "scenarios: [short.yaml]\nseedz: 3\n",
                    "bad.yaml:2:1: 'seedz' is not a known key; allowed here:"},
        BadCampaign{"ZeroSeeds", "scenarios: [short.yaml]\nseeds: 0\n",
                    "bad.yaml:2:8: 'seeds' must be an integer from 1 to 100000, got 0"},
        BadCampaign{"NegativeSeeds", "scenarios: [short.yaml]\nseeds: -2\n",
                    "bad.yaml:2:8: 'seeds' expected a non-negative integer, got '-2'"},
        BadCampaign{"SeedRangeOverflows",
                    "scenarios: [short.yaml]\nseeds: 2\nseed_base: 18446744073709551615\n",
                    "'seed_base' the seeds 18446744073709551615 .. 18446744073709551615 + 1 pass "
                    "2^64 - 1"},
        BadCampaign{"SeedBaseNotUint64",
                    "scenarios: [short.yaml]\nseeds: 2\nseed_base: 18446744073709551616\n",
                    "bad.yaml:3:12: 'seed_base' expected a non-negative integer"},
        BadCampaign{"ScenarioDoesNotLoad", "name: c\nscenarios:\n  - short.yaml\n  - nope.yaml\n",
                    "bad.yaml:4:5: 'scenarios[1]' '"},
        BadCampaign{"NoScenarios", "name: c\nseeds: 2\n", "'scenarios' is required"},
        BadCampaign{"EmptyScenarios", "scenarios: []\n",
                    "'scenarios' must be a non-empty list of scenario files"},
        BadCampaign{"UnknownConfiguration", "scenarios: [short.yaml]\nconfigurations: [rio, lio]\n",
                    "'configurations' unknown configuration 'lio' (allowed:"},
        BadCampaign{"SweepUnknownKeyPath",
                    "scenarios: [short.yaml]\nsweep: {param: trajectory.speed, values: [2, 3]}\n",
                    "'sweep' on "},
        BadCampaign{"SweepRepeatedValue",
                    "scenarios: [short.yaml]\nsweep: {param: trajectory.speed_mps, values: [2, 2]}\n",
                    "'sweep.values' '2' is given twice"},
        BadCampaign{"PriorsWithoutSeeds",
                    "scenarios: [short.yaml]\npriors: {radar_mount_sigma_deg: 2}\n",
                    "'priors' draws need seeds"},
        BadCampaign{"PriorOutOfRange",
                    "scenarios: [short.yaml]\nseeds: 2\npriors: {radar_mount_sigma_deg: -1}\n",
                    "'priors.radar_mount_sigma_deg' must be"},
        BadCampaign{"BadName", "name: a/b\nscenarios: [short.yaml]\n", "'name' must be a folder"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(CampaignFile, ScenarioThatFailsToLoadSaysWhy) {
  writeFile(kTmp + "/bad_scenario.yaml", "name: x\nscene: {type: flat}\ntrajectory: {speed_mps: -1}\n");
  const std::string what = refusal("scenarios: [" + kTmp + "/bad_scenario.yaml]\n");
  EXPECT_NE(what.find("does not load: line 3: 'trajectory.speed_mps' must be"), std::string::npos)
      << what;
}

TEST(CampaignFile, ReadsEveryKey) {
  const CampaignSpec s = parseCampaignSpec(
      "name: mc\nscenarios: [short.yaml]\nconfigurations: [rio, radvio]\nseeds: 3\n"
      "seed_base: 10\nscene_seeds: true\nduration_s: 2\nout: /tmp/x\n"
      "sweep: {param: trajectory.speed_mps, values: [2, 3], set: {trajectory.hold_s: 1}, name: sp}\n"
      "priors: {radar_mount_sigma_deg: 2, accelerometer_bias_sigma: 0.05, "
      "gyroscope_bias_sigma: 0.001}\n",
      "c.yaml", kScenarios);
  EXPECT_EQ(s.name, "mc");
  EXPECT_EQ(s.scenario_files, std::vector<std::string>{kScenarios + "/short.yaml"});
  EXPECT_EQ(s.configurations, (std::vector<std::string>{"rio", "radvio"}));
  EXPECT_EQ(s.seeds, 3u);
  EXPECT_EQ(s.seed_base, 10u);
  EXPECT_TRUE(s.scene_seeds);
  EXPECT_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.out, "/tmp/x");
  ASSERT_TRUE(s.sweep);
  EXPECT_EQ(s.sweep->parameter, "trajectory.speed_mps");
  EXPECT_EQ(s.sweep->values, (std::vector<std::string>{"2", "3"}));
  EXPECT_EQ(s.sweep->fixed.size(), 1u);
  EXPECT_EQ(s.sweep->name, "sp");
  EXPECT_EQ(s.priors.radar_mount_sigma_deg, 2.0);
  EXPECT_EQ(s.priors.accelerometer_bias_sigma, 0.05);
  EXPECT_EQ(s.priors.gyroscope_bias_sigma, 0.001);
}

// The campaign files of the repository (campaigns/*.yaml) load and plan.
class RepositoryCampaign : public ::testing::TestWithParam<std::string> {};

TEST_P(RepositoryCampaign, LoadsAndPlans) {
  const CampaignSpec spec =
      loadCampaignSpec(std::string(RVIO_SOURCE_DIR) + "/campaigns/" + GetParam() + ".yaml");
  const CampaignPlan plan = planCampaign(spec);
  EXPECT_EQ(plan.runs.size(), spec.scenario_files.size() * spec.seeds.value_or(1));
}

INSTANTIATE_TEST_SUITE_P(Files, RepositoryCampaign, ::testing::Values("short_mc", "paper_mc"),
                         [](const auto& info) { return info.param; });

TEST(CampaignFile, SeedRangeCheck) {
  EXPECT_EQ(checkSeedRange(1, UINT64_MAX), "");
  EXPECT_NE(checkSeedRange(2, UINT64_MAX), "");
  EXPECT_NE(checkSeedRange(0, 1), "");
  EXPECT_EQ(checkSeedRange(10, UINT64_MAX - 9), "");
  EXPECT_NE(checkSeedRange(11, UINT64_MAX - 9), "");
}

CampaignSpec monteCarlo(const std::string& out) {
  CampaignSpec spec = parseCampaignSpec(
      "name: mc\nscenarios: [short.yaml, pipeline_short.yaml]\nseeds: 3\nseed_base: 7\n"
      "duration_s: 2\nout: " + out + "\n",
      "mc.yaml", kScenarios);
  return spec;
}

TEST(CampaignPlan, ScenarioTimesSeedsInOrder) {
  const CampaignPlan plan = planCampaign(monteCarlo(kTmp + "/plan"));
  ASSERT_EQ(plan.runs.size(), 6u);
  const Scenario first = loadScenario(kScenarios + "/short.yaml");
  for (int i = 0; i < 6; ++i) {
    const CampaignRunSpec& r = plan.runs[i];
    EXPECT_EQ(r.index, i);
    EXPECT_EQ(r.seed, 7u + i % 3);
    EXPECT_EQ(r.variant, "");
    EXPECT_EQ(r.scenario, i < 3 ? first.name : "pipeline_short");
    EXPECT_EQ(r.name, r.scenario + "_s" + std::to_string(r.seed));
    EXPECT_EQ(r.run_dir, kTmp + "/plan/runs/" + r.name);
    EXPECT_EQ(r.scenario_file, kTmp + "/plan/scenarios/" + r.name + ".yaml");
    const Scenario s = parseScenario(r.scenario_yaml, r.name, kScenarios);
    EXPECT_EQ(s.seed, r.seed);
    EXPECT_EQ(s.name, r.name);
    EXPECT_EQ(s.duration_s, 2.0);
  }
}

TEST(CampaignPlan, SweepTimesSeeds) {
  const CampaignSpec spec = parseCampaignSpec(
      "scenarios: [pipeline_short.yaml]\nseeds: 2\n"
      "sweep: {param: trajectory.speed_mps, values: [2, 3.5]}\n",
      "sw.yaml", kScenarios);
  const CampaignPlan plan = planCampaign(spec);
  ASSERT_EQ(plan.runs.size(), 4u);
  EXPECT_EQ(plan.out_dir, "runs/campaigns/sw");
  EXPECT_EQ(plan.runs[0].variant, "speed_mps=2");
  EXPECT_EQ(plan.runs[1].variant, "speed_mps=2");
  EXPECT_EQ(plan.runs[3].variant, "speed_mps=3.5");
  EXPECT_EQ(plan.runs[3].name, "pipeline_short_speed_mps_3.5_s2");
  EXPECT_EQ(plan.runs[3].scenario, "pipeline_short");
  EXPECT_EQ(parseScenario(plan.runs[3].scenario_yaml, "v", kScenarios).trajectory.speed_mps, 3.5);
}

TEST(CampaignPlan, WithoutSeedsARunIsTheScenarioFileItself) {
  CampaignSpec spec = parseCampaignSpec("scenarios: [short.yaml]\n", "one.yaml", kScenarios);
  const CampaignPlan plan = planCampaign(spec);
  ASSERT_EQ(plan.runs.size(), 1u);
  EXPECT_EQ(plan.runs[0].scenario_file, kScenarios + "/short.yaml");
  EXPECT_EQ(plan.runs[0].seed, loadScenario(kScenarios + "/short.yaml").seed);
  spec.seed = 42;  // --seed: a copy with the seed replaced
  const CampaignPlan seeded = planCampaign(spec);
  EXPECT_NE(seeded.runs[0].scenario_file, kScenarios + "/short.yaml");
  EXPECT_EQ(seeded.runs[0].seed, 42u);
  EXPECT_EQ(parseScenario(seeded.runs[0].scenario_yaml, "s", kScenarios).seed, 42u);
}

TEST(CampaignPlan, DrawsAreTheSeedsOwnAndWrittenDown) {
  CampaignSpec spec = monteCarlo(kTmp + "/draws");
  spec.priors.accelerometer_bias_sigma = 0.05;
  const CampaignPlan a = planCampaign(spec), b = planCampaign(spec);
  const Scenario base = loadScenario(kScenarios + "/short.yaml");
  for (size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].scenario_yaml, b.runs[i].scenario_yaml);  // the same bytes
    EXPECT_EQ(a.runs[i].config_yaml, b.runs[i].config_yaml);
  }
  for (int i = 0; i < 3; ++i) {
    const CampaignRunSpec& r = a.runs[i];
    const Scenario s = parseScenario(r.scenario_yaml, r.name, kScenarios);
    // the prior error: the hand measurement plus sigma * N(0, 1) of the seed's stream
    const rvio::RandomStream stream(r.seed, "campaign.radar_mount_prior");
    for (int k = 0; k < 3; ++k) {
      const double want =
          base.estimator.radar_rotation_prior_error_deg[k] + 1.35 * stream.normal(0, k);
      EXPECT_NEAR(s.estimator.radar_rotation_prior_error_deg[k], want, 1e-6) << r.name << " " << k;
    }
    EXPECT_EQ(s.sensors.imu.accelerometer_turn_on_bias, 0.05);
    EXPECT_EQ(s.scene.spec.seed, base.scene.spec.seed);  // scene fixed without scene_seeds
    // config.yaml: the effective scenario (it loads), then the draws
    const std::string doc1 = r.config_yaml.substr(0, r.config_yaml.find("\n---\n") + 1);
    EXPECT_EQ(parseScenario(doc1, "config.yaml", kScenarios).estimator.radar_rotation_prior_error_deg,
              s.estimator.radar_rotation_prior_error_deg);
    // ... the very text the loader gives for the run's scenario file
    EXPECT_NE(doc1.find(scenarioToYaml(s)), std::string::npos) << doc1;
    std::vector<YAML::Node> docs = YAML::LoadAll(r.config_yaml);
    ASSERT_EQ(docs.size(), 2u) << r.config_yaml;
    const YAML::Node d = docs[1]["campaign_draws"];
    EXPECT_EQ(d["seed"].as<uint64_t>(), r.seed);
    const rvio::sensors::ImuNoiseModel imu(s.sensors.imu, r.seed);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(d["accelerometer_turn_on_bias_m_s2"][k].as<double>(), imu.accelerometerBias()[k],
                  1e-9);
      EXPECT_NEAR(d["gyroscope_turn_on_bias_rad_s"][k].as<double>(), imu.gyroscopeBias()[k], 1e-12);
      EXPECT_NEAR(d["radar_rotation_prior_error_deg"][k].as<double>(),
                  s.estimator.radar_rotation_prior_error_deg[k], 1e-6);
    }
  }
  EXPECT_NE(a.runs[0].scenario_yaml, a.runs[1].scenario_yaml);  // seeds differ
  spec.scene_seeds = true;
  const CampaignPlan scenes = planCampaign(spec);
  EXPECT_EQ(parseScenario(scenes.runs[1].scenario_yaml, "s", kScenarios).scene.spec.seed,
            scenes.runs[1].seed);
}

TEST(CampaignPlan, RunsCsvRoundTrip) {
  const CampaignPlan plan = planCampaign(monteCarlo(kTmp + "/csv"));
  fs::remove_all(kTmp + "/csv");
  writeCampaignPlan(plan, 4);
  const std::vector<CampaignRunSpec> back =
      parseRunsCsv(readFile(kTmp + "/csv/runs.csv"), "runs.csv");
  ASSERT_EQ(back.size(), plan.runs.size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].index, plan.runs[i].index);
    EXPECT_EQ(back[i].scenario, plan.runs[i].scenario);
    EXPECT_EQ(back[i].seed, plan.runs[i].seed);
    EXPECT_EQ(back[i].run_dir, plan.runs[i].run_dir);
    EXPECT_EQ(back[i].scenario_file, plan.runs[i].scenario_file);
    // --only 4: that run's scenario file alone
    EXPECT_EQ(fs::exists(plan.runs[i].scenario_file), i == 4) << i;
  }
  EXPECT_EQ(readFile(plan.runs[4].scenario_file), plan.runs[4].scenario_yaml);
  EXPECT_THROW(parseRunsCsv("index,scenario\n", "r.csv"), std::runtime_error);
  try {
    parseRunsCsv("index,scenario,variant,seed,run_dir,scenario_file\n0,a,,x,d,f\n", "r.csv");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("r.csv: line 2"), std::string::npos) << e.what();
  }
}

// ---- the runner, with a stand-in for radvio ----

// `fake run FILE --progress P --out DIR ...`: writes DIR/<file stem>/metrics.json and appends the
// stem (and " --force" if given) to DIR/../flown.txt; exits 1 without results for the stem in $FAIL_RUN.
std::string fakeRadvio(const std::string& dir) {
  const std::string exe = dir + "/fake_radvio.sh";
  writeFile(exe,
            "#!/bin/sh\n"
            "name=$(basename \"$2\" .yaml)\n"
            "case \" $* \" in *\" --force \"*) name=\"$name --force\";; esac\n"
            "echo \"$name\" >> \"$6/../flown.txt\"\n"
            "name=$(basename \"$2\" .yaml)\n"
            "[ \"$name\" = \"$FAIL_RUN\" ] && exit 1\n"
            "mkdir -p \"$6/$name\" && echo '{}' > \"$6/$name/metrics.json\"\n");
  fs::permissions(exe, fs::perms::owner_all);
  return exe;
}

std::vector<std::string> flown(const std::string& out) {
  std::vector<std::string> names;
  std::istringstream in(readFile(out + "/flown.txt"));
  for (std::string l; std::getline(in, l);) names.push_back(l);
  fs::remove(out + "/flown.txt");
  std::sort(names.begin(), names.end());  // runs end in any order
  return names;
}

class CampaignRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test: ctest runs them side by side
    out_ = kTmp + "/runner_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(out_);
    plan_ = planCampaign(monteCarlo(out_));
    writeCampaignPlan(plan_);
    exe_ = fakeRadvio(out_);
    options_.out = std::fopen("/dev/null", "w");
  }
  void TearDown() override { std::fclose(options_.out); }
  CampaignOutcome fly() { return runCampaign(plan_, exe_, options_); }

  std::string out_, exe_;
  CampaignPlan plan_;
  CampaignRunOptions options_;
};

TEST_F(CampaignRunner, CompleteRunsAreNotFlownAgain) {
  const CampaignOutcome first = fly();
  EXPECT_EQ(first.flown, 6);
  EXPECT_EQ(first.failed, 0);
  EXPECT_EQ(flown(out_).size(), 6u);
  for (const CampaignRunSpec& r : plan_.runs) {
    EXPECT_TRUE(fs::exists(runMarkerFile(out_, r))) << r.name;
    EXPECT_EQ(readFile(runConfigFile(out_, r)), r.config_yaml);
    EXPECT_EQ(fs::directory_iterator(r.run_dir)->path().filename(), "metrics.json");  // alone
  }
  const CampaignOutcome again = fly();
  EXPECT_EQ(again.flown, 0);
  EXPECT_EQ(again.skipped, 6);
  EXPECT_TRUE(flown(out_).empty());
  options_.force = true;
  EXPECT_EQ(fly().flown, 6);
  EXPECT_EQ(flown(out_).size(), 6u);
}

TEST_F(CampaignRunner, IncompleteRunsAreFlownAgain) {
  fly();
  flown(out_);
  fs::remove(runMarkerFile(out_, plan_.runs[1]));  // killed after metrics.json
  fs::remove_all(plan_.runs[4].run_dir);          // killed early
  writeFile(runMarkerFile(out_, plan_.runs[2]), "complete: something else\n");  // another run's
  const CampaignOutcome o = fly();
  EXPECT_EQ(o.flown, 3);
  EXPECT_EQ(o.skipped, 3);
  std::vector<std::string> want = {plan_.runs[1].name, plan_.runs[2].name, plan_.runs[4].name};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(flown(out_), want);
}

TEST_F(CampaignRunner, AFailedRunStaysIncomplete) {
  setenv("FAIL_RUN", plan_.runs[3].name.c_str(), 1);
  const CampaignOutcome o = fly();
  unsetenv("FAIL_RUN");
  EXPECT_EQ(o.failed, 1);
  EXPECT_NE(o.runs[3].exit_code, 0);
  EXPECT_FALSE(runComplete(out_, plan_.runs[3], campaignFingerprint(exe_, {})));
  EXPECT_TRUE(runComplete(out_, plan_.runs[2], campaignFingerprint(exe_, {})));
  flown(out_);
  const CampaignOutcome retry = fly();
  EXPECT_EQ(retry.flown, 1);
  EXPECT_EQ(flown(out_), std::vector<std::string>{plan_.runs[3].name});
}

TEST_F(CampaignRunner, TheRunFoldersManifestDecidesToo) {
  fly();
  flown(out_);
  writeFile(plan_.runs[0].run_dir + "/manifest.txt", "radvio output folder\nstate: writing\n");
  writeFile(plan_.runs[1].run_dir + "/manifest.txt",
            "radvio output folder\nfile metrics.json\nstate: complete\n");
  const CampaignOutcome o = fly();
  EXPECT_EQ(o.flown, 1);  // the run killed while writing; radvio run replaces it (--force)
  EXPECT_EQ(flown(out_), std::vector<std::string>{plan_.runs[0].name + " --force"});
  options_.force = true;  // every run: --force only where a manifest is
  fly();
  const std::vector<std::string> all = flown(out_);
  EXPECT_EQ(std::count_if(all.begin(), all.end(),
                          [](const std::string& l) { return l.find("--force") != std::string::npos; }),
            2);
}

TEST_F(CampaignRunner, OnlyFliesOneRun) {
  options_.only = 2;
  const CampaignOutcome o = fly();
  EXPECT_EQ(o.flown, 1);
  EXPECT_EQ(flown(out_), std::vector<std::string>{plan_.runs[2].name});
  EXPECT_FALSE(fs::exists(plan_.runs[0].run_dir));
}

TEST_F(CampaignRunner, OtherArgumentsMeanIncomplete) {
  fly();
  flown(out_);
  options_.run_args = {"--configs", "rio"};
  EXPECT_EQ(fly().flown, 6);
}

// ---- the lock ----

TEST(CampaignLock, ASecondCampaignInTheFolderIsRefused) {
  const std::string dir = kTmp + "/lock";
  fs::remove_all(dir);
  {
    const CampaignLock first(dir);
    try {
      const CampaignLock second(dir);
      ADD_FAILURE() << "a second lock was taken";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("another campaign is running in this folder (pid " +
                                           std::to_string(::getpid()) + ")"),
                std::string::npos)
          << e.what();
    }
    EXPECT_THROW(CampaignLock(dir, 3), std::runtime_error);  // nor a run of it
  }
  EXPECT_NO_THROW(CampaignLock{dir});  // released
  {
    const CampaignLock a(dir, 1), b(dir, 2);  // array tasks side by side
    EXPECT_THROW(CampaignLock(dir, 1), std::runtime_error);
    EXPECT_THROW(CampaignLock{dir}, std::runtime_error);
  }
}

TEST(CampaignLock, AStaleLockFileDoesNotBlock) {
  const std::string dir = kTmp + "/stale";
  fs::remove_all(dir);
  writeFile(dir + "/campaign.lock", "pid 999999\n");  // left by a process that died
  EXPECT_NO_THROW(CampaignLock{dir});
  // a live process holding it blocks; once it is killed, the lock is free
  rvio::process::Child holder = rvio::process::spawn(
      {"sh", "-c", "exec 9>>\"$0\"; flock 9; exec sleep 30", dir + "/campaign.lock"});
  bool blocked = false;
  for (int i = 0; i < 1000 && !blocked; ++i) {  // until flock has taken it (20 s)
    try {
      const CampaignLock probe(dir);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } catch (const std::runtime_error&) {
      blocked = true;
    }
  }
  EXPECT_TRUE(blocked);
  holder.kill(SIGKILL);
  holder.wait();
  EXPECT_NO_THROW(CampaignLock{dir});
}

}  // namespace
