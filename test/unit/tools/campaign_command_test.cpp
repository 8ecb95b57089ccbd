// `radvio campaign` end to end on a short scenario cropped to 3 s: a bad campaign file is refused
// before anything flies; `--only K` flies run K alone; a campaign killed half-way flies only its
// missing runs when run again.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "rvio/process/process.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::test_support::radvio;
using rvio::test_support::readFile;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/campaign_command";
const std::string kField =
    std::string(RVIO_SOURCE_DIR) + "/scenarios/short/field1_short.yaml";

// A campaign of field1_short cropped to 3 s, `seeds` seeds from 5, written to kTmp/<name>.yaml.
std::string campaignFile(const std::string& name, int seeds) {
  fs::create_directories(kTmp);
  const std::string file = kTmp + "/" + name + ".yaml";
  std::ofstream(file) << "name: " << name << "\nscenarios: [" << kField << "]\nseeds: " << seeds
                      << "\nseed_base: 5\nduration_s: 3\nconfigurations: [rio, radvio]\nout: "
                      << kTmp << "/" << name << "\n";
  return file;
}

fs::file_time_type modified(const std::string& path) { return fs::last_write_time(path); }

// The run folder of a completion marker DIR/complete/<run>: DIR/runs/<run>.
std::string runFolder(const std::string& marker) {
  const fs::path m(marker);
  return (m.parent_path().parent_path() / "runs" / m.filename()).string();
}

TEST(CampaignCommand, BadInputIsRefusedBeforeFlying) {
  fs::create_directories(kTmp);
  const std::string bad = kTmp + "/bad.yaml";
  std::ofstream(bad) << "scenarios: [" << kField << "]\nseedz: 2\nout: " << kTmp << "/bad\n";
  auto r = radvio({"campaign", bad});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(bad + ":2:1: 'seedz' is not a known key"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(kTmp + "/bad"));
  const std::string file = campaignFile("refused", 2);
  r = radvio({"campaign", file, "--only", "2"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--only 2: the campaign has 2 runs, numbered 0 to 1"), std::string::npos)
      << r.output;
  r = radvio({"campaign", file, "--seeds", "2", "--seed-base", "18446744073709551615"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pass 2^64 - 1"), std::string::npos) << r.output;
  r = radvio({"campaign", file, "--seeds", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(kTmp + "/refused/runs"));
}

TEST(CampaignCommand, OnlyFliesOneRunAndTheRestFliesTheOther) {
  const std::string file = campaignFile("two", 2);
  const std::string out = kTmp + "/two";
  fs::remove_all(out);
  auto r = radvio({"campaign", file, "--only", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string s5 = out + "/runs/field1_short_s5", s6 = out + "/runs/field1_short_s6";
  EXPECT_FALSE(fs::exists(s5)) << r.output;
  ASSERT_TRUE(fs::exists(out + "/complete/field1_short_s6")) << r.output;
  EXPECT_TRUE(fs::exists(s6 + "/metrics.json"));
  const std::string config = readFile(out + "/configs/field1_short_s6.yaml");
  EXPECT_NE(config.find("\nseed: 6\n"), std::string::npos) << config;
  EXPECT_NE(config.find("campaign_draws:"), std::string::npos) << config;
  EXPECT_EQ(readFile(out + "/runs.csv"),
            "index,scenario,variant,seed,run_dir,scenario_file\n"
            "0,field1_short,,5," + s5 + "," + out + "/scenarios/field1_short_s5.yaml\n"
            "1,field1_short,,6," + s6 + "," + out + "/scenarios/field1_short_s6.yaml\n");
  EXPECT_FALSE(fs::exists(out + "/campaign.md"));  // --only does not merge
  const auto before = modified(s6 + "/metrics.json");

  r = radvio({"campaign", file});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 of 2 runs complete already"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 runs: 1 flown (0 failed), 1 complete already"), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(out + "/complete/field1_short_s5"));
  EXPECT_EQ(modified(s6 + "/metrics.json"), before);  // not flown again
  // merged: one row per run x configuration
  const std::string csv = readFile(out + "/campaign.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2) << csv;
  EXPECT_NE(csv.find(",field1_short,,6,radvio,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out + "/campaign.md"));
  EXPECT_TRUE(fs::exists(out + "/campaign.json"));
  // the two seeds flew different noise: different estimates
  EXPECT_NE(readFile(s5 + "/rio.tum"), readFile(s6 + "/rio.tum"));
}

TEST(CampaignCommand, CheckHoldsTheScenariosToTheirExpectedOutcome) {
  // field1_short with a bound no flight meets: APE mean below 1 µm
  std::string yaml = readFile(kField);
  yaml = yaml.substr(0, yaml.find("\nexpected:")) +
         "\nexpected:\n  rio: {failure_rate_max: 1, ape_mean_max_m: 0.000001}\n";
  yaml.replace(yaml.find("name: field1_short"), 18, "name: tight");
  fs::create_directories(kTmp);
  std::ofstream(kTmp + "/tight.yaml") << yaml;
  const std::string file = kTmp + "/check.yaml";
  std::ofstream(file) << "scenarios: [tight.yaml]\nseeds: 1\nduration_s: 3\n"
                      << "configurations: [rio]\nout: " << kTmp << "/check\n";
  fs::remove_all(kTmp + "/check");
  auto r = radvio({"campaign", file, "--check", "--only", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = radvio({"campaign", file, "--check"});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("expected outcome not met: tight: rio: APE mean"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("campaign check: 1 expectations not met"), std::string::npos)
      << r.output;
  r = radvio({"campaign", file});  // without --check: complete already, merged, exit 0
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(CampaignCommand, KilledHalfWayFliesOnlyTheMissingRuns) {
  const std::string file = campaignFile("killed", 3);
  const std::string out = kTmp + "/killed";
  fs::remove_all(out);
  rvio::process::Child c = rvio::process::spawn(
      {RVIO_RADVIO_EXE, "campaign", file, "--jobs", "1"},
      {rvio::process::Output::toFile(kTmp + "/killed.log"), ""});
  // the campaign's completion markers of its three runs
  const std::vector<std::string> runs = {out + "/complete/field1_short_s5",
                                         out + "/complete/field1_short_s6",
                                         out + "/complete/field1_short_s7"};
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(runs[0]) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(240)) {
    ASSERT_FALSE(c.poll()) << readFile(kTmp + "/killed.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(runs[0])) << readFile(kTmp + "/killed.log");
  c.kill(SIGTERM);
  EXPECT_EQ(c.wait(), 130) << readFile(kTmp + "/killed.log");
  EXPECT_NE(readFile(kTmp + "/killed.log").find("INTERRUPTED"), std::string::npos);
  std::vector<std::string> complete;
  for (const std::string& r : runs) {
    if (fs::exists(r)) complete.push_back(r);
  }
  ASSERT_LT(complete.size(), 3u);
  std::vector<fs::file_time_type> times;
  for (const std::string& r : complete) times.push_back(modified(runFolder(r) + "/metrics.json"));

  const auto r = radvio({"campaign", file, "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(complete.size()) + " of 3 runs complete already"),
            std::string::npos)
      << r.output;
  for (size_t i = 0; i < complete.size(); ++i) {
    EXPECT_EQ(modified(runFolder(complete[i]) + "/metrics.json"), times[i]) << complete[i];
  }
  for (const std::string& run : runs) EXPECT_TRUE(fs::exists(run)) << run;
  // the merge of the three seeds: every statistic recomputed from campaign.csv agrees
  const auto check = rvio::process::runProcess(
      {"python3", std::string(RVIO_SOURCE_DIR) + "/tools/check_campaign_stats.py", out});
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
