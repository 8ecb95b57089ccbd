// Tests for eval/src/campaign_results.cpp: merging run folders, the statistics per scenario ×
// configuration, the paired comparisons and the three result files, on hand-computed samples.
#include "rvio/eval/campaign_results.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../../support/files.h"
#include "rvio/eval/json_io.h"
#include "rvio/eval/plots.h"
#include "rvio/eval/run_folder.h"
#include "rvio/eval/run_metrics.h"

using namespace rvio::eval;
using rvio::test_support::readFile;

namespace {

// t(0.975; 2)·0.1/√3 and t(0.975; 1)·0.1 (hand-computed with the closed forms of df 1 and 2)
constexpr double kHalfWidth3Of01 = 0.2484137712;
constexpr double kHalfWidth2Of01 = 1.2706204736;

ConfigurationMetrics config(const std::string& name, double ape, bool failed = false,
                            const std::string& reason = "") {
  ConfigurationMetrics c;
  c.name = name;
  c.ape_m = ape;
  c.rpe10_m = ape / 10;
  c.drift_cm_per_m = ape * 2;
  c.return_to_start_cm_per_m = ape * 3;
  c.failed = failed;
  c.failure_reason = reason;
  return c;
}

// forest1, three seeds: radvio APE 0.1 0.2 0.3; rrxio 0.2 0.4 0.3; vio 0.5, failed, 0.7
RunMetrics forestRun(int seed) {
  RunMetrics m;
  m.scenario = "forest1";
  m.length_m = 100;
  m.duration_s = 60;
  m.real_time_factor = 1;
  const double radvio[] = {0.1, 0.2, 0.3}, rrxio[] = {0.2, 0.4, 0.3}, vio[] = {0.5, 9, 0.7};
  m.configurations = {config("vio", vio[seed], seed == 1, "lost track"),
                      config("radvio", radvio[seed]), config("rrxio", rrxio[seed])};
  return m;
}

class CampaignFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("campaign_results_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs 0..2 are forest1 with seeds 10, 11, 12, complete; run 3 (seed 13) has no metrics.json.
  std::vector<CampaignRun> writeForestCampaign() {
    std::vector<CampaignRun> runs;
    for (int i = 0; i < 4; ++i) {
      CampaignRun r;
      r.index = i;
      r.scenario = "forest1";
      r.seed = 10 + static_cast<uint64_t>(i);
      r.run_dir = (dir_ / ("run" + std::to_string(i))).string();
      std::filesystem::create_directories(r.run_dir);
      if (i < 3) {
        writeRunMetrics(r.run_dir + "/metrics.json", forestRun(i));
      }
      runs.push_back(r);
    }
    return runs;
  }

  std::filesystem::path dir_;
};

}  // namespace

TEST_F(CampaignFolder, StatisticsOverSeedsExcludeFailedRuns) {
  const CampaignResults r = mergeCampaign(writeForestCampaign());
  EXPECT_EQ(r.configurations, (std::vector<std::string>{"vio", "radvio", "rrxio"}));
  ASSERT_EQ(r.rows.size(), 12u);  // 4 runs × 3 configurations

  const CampaignCell* radvio = r.find("forest1", "", "radvio");
  ASSERT_TRUE(radvio);
  EXPECT_EQ(radvio->completed, 3);
  EXPECT_EQ(radvio->failed, 0);
  EXPECT_EQ(radvio->missing, 1);
  const SampleSummary* ape = radvio->metric("ape_m");
  ASSERT_TRUE(ape);
  EXPECT_EQ(ape->n, 3u);
  EXPECT_NEAR(ape->mean, 0.2, 1e-12);
  EXPECT_NEAR(*ape->std, 0.1, 1e-12);
  EXPECT_NEAR(*ape->ci_low, 0.2 - kHalfWidth3Of01, 1e-9);
  EXPECT_NEAR(*ape->ci_high, 0.2 + kHalfWidth3Of01, 1e-9);
  EXPECT_NEAR(radvio->metric("drift_cm_per_m")->mean, 0.4, 1e-12);

  // vio: one of three failed; the statistics are over 0.5 and 0.7 only
  const CampaignCell* vio = r.find("forest1", "", "vio");
  ASSERT_TRUE(vio);
  EXPECT_EQ(vio->failed, 1);
  EXPECT_EQ(vio->completed, 3);
  EXPECT_NEAR(*vio->failureRate(), 1.0 / 3.0, 1e-15);
  EXPECT_EQ(vio->reasons.at("lost track"), 1);
  EXPECT_EQ(vio->metric("ape_m")->n, 2u);
  EXPECT_NEAR(vio->metric("ape_m")->mean, 0.6, 1e-12);
  EXPECT_NEAR(*vio->metric("ape_m")->ci_high, 0.6 + kHalfWidth2Of01, 1e-9);
  EXPECT_EQ(vio->metric("ape_m")->max, 0.7);  // the failed run's 9 is not in it
}

TEST_F(CampaignFolder, PairedComparisonsUseTheSameRuns) {
  const CampaignResults r = mergeCampaign(writeForestCampaign());
  const auto find = [&](const std::string& other, const std::string& metric) {
    for (const CampaignComparison& c : r.comparisons) {
      if (c.other == other && c.metric == metric) return &c;
    }
    return static_cast<const CampaignComparison*>(nullptr);
  };
  const CampaignComparison* rrxio = find("rrxio", "ape_m");
  ASSERT_TRUE(rrxio);
  EXPECT_EQ(rrxio->reference, "radvio");
  EXPECT_EQ(rrxio->difference.n, 3u);
  EXPECT_NEAR(rrxio->difference.mean, -0.1, 1e-12);
  EXPECT_NEAR(*rrxio->difference.ci_low, -0.1 - kHalfWidth3Of01, 1e-9);
  EXPECT_NEAR(rrxio->difference.win_rate, 2.5 / 3.0, 1e-12);
  // vio failed on seed 11: the pairs are seeds 10 and 12, d = −0.4 −0.4
  const CampaignComparison* vio = find("vio", "ape_m");
  ASSERT_TRUE(vio);
  EXPECT_EQ(vio->difference.n, 2u);
  EXPECT_NEAR(vio->difference.mean, -0.4, 1e-12);
  EXPECT_NEAR(*vio->difference.std, 0.0, 1e-12);
  EXPECT_EQ(vio->difference.wins, 2u);
  EXPECT_EQ(vio->only_reference_ok, 1);
  EXPECT_EQ(vio->only_other_ok, 0);
  EXPECT_FALSE(find("radvio", "ape_m"));  // not compared with itself
}

TEST_F(CampaignFolder, FilesHoldEveryRowAndTheStatistics) {
  const CampaignResults r = mergeCampaign(writeForestCampaign());
  const std::string out = (dir_ / "out").string();
  writeCampaignResults(r, out);
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
  const std::string csv = readFile(out + "/campaign.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "index,scenario,variant,seed,configuration,status,ape_m,rpe10_m,drift_cm_per_m,"
            "return_to_start_cm_per_m,drift_variant,reason");
  EXPECT_NE(csv.find("\n0,forest1,,10,radvio,ok,0.1,0.01,0.2,0.30000000000000004,final,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n1,forest1,,11,vio,failed,9,0.9,18,27,final,lost track\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n3,forest1,,13,rrxio,missing,,,,,final,no metrics.json in "),
            std::string::npos)
      << csv;

  const auto json = parseJson(readFile(out + "/campaign.json"), "campaign.json");
  EXPECT_EQ(json["reference_configuration"], "radvio");
  EXPECT_EQ(json["runs"].size(), 12u);
  bool seen = false;
  for (const auto& cell : json["statistics"]) {
    if (cell["configuration"] != "radvio") continue;
    seen = true;
    EXPECT_EQ(cell["completed"], 3);
    EXPECT_EQ(cell["missing"], 1);
    EXPECT_NEAR(cell["metrics"]["ape_m"]["ci95_high"].get<double>(), 0.2 + kHalfWidth3Of01, 1e-9);
  }
  EXPECT_TRUE(seen);

  const std::string md = readFile(out + "/campaign.md");
  EXPECT_NE(md.find("| forest1 | 3 of 4 | 0.600 ± 0.141 (1/3 ×) | 0.200 ± 0.100 | "
                    "0.300 ± 0.100 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- forest1 / vio: 1× lost track"), std::string::npos) << md;
  EXPECT_EQ(md.find("**"), std::string::npos) << "the CIs overlap: nothing is bold\n" << md;
}

TEST(CampaignTable, BoldOnlyWhereTheCiLiesBelowTheNextOne) {
  std::vector<CampaignRow> rows;
  const auto add = [&](int index, const std::string& config, double ape) {
    CampaignRow row;
    row.index = index;
    row.scenario = "field1";
    row.seed = static_cast<uint64_t>(index);
    row.configuration = config;
    row.status = "ok";
    row.ape_m = ape;
    row.rpe10_m = 1.0 + 0.01 * index;  // the same for both: overlapping CIs
    rows.push_back(row);
  };
  for (int i = 0; i < 3; ++i) {
    add(i, "radvio", 0.10 + 0.01 * i);  // mean 0.11, CI ±0.025
    add(i, "rrxio", 0.50 + 0.01 * i);   // mean 0.51
  }
  const std::string md = formatCampaignResults(campaignFromRows(rows)).markdown;
  EXPECT_NE(md.find("| field1 | 3 | **0.110 ± 0.010** | 0.510 ± 0.010 | 1.010 ± 0.010 | "
                    "1.010 ± 0.010 | − | − |"),
            std::string::npos)
      << md;
}

TEST(CampaignTable, VariantsAreRowsOfTheirOwnInRunOrderAfterThePaperScenarios) {
  std::vector<CampaignRow> rows;
  int index = 0;
  for (const auto& [scenario, variant] :
       std::vector<std::pair<std::string, std::string>>{{"my_scene", "speed_mps=4"},
                                                        {"my_scene", "speed_mps=2"},
                                                        {"forest2", ""},
                                                        {"forest1", ""}}) {
    CampaignRow row;
    row.index = index++;
    row.scenario = scenario;
    row.variant = variant;
    row.configuration = "radvio";
    row.status = "failed";
    row.reason = "diverged";
    rows.push_back(row);
  }
  const CampaignResults r = campaignFromRows(rows);
  ASSERT_EQ(r.cells.size(), 4u);
  EXPECT_EQ(r.cells[0].scenario, "forest1");
  EXPECT_EQ(r.cells[1].scenario, "forest2");
  EXPECT_EQ(r.cells[2].variant, "speed_mps=4");
  EXPECT_EQ(r.cells[3].variant, "speed_mps=2");
  EXPECT_EQ(*r.cells[3].failureRate(), 1.0);
  const std::string md = formatCampaignResults(r).markdown;
  EXPECT_NE(md.find("| my_scene (speed_mps=2) | 1 | × (1/1 ×) |"), std::string::npos) << md;
}

TEST_F(CampaignFolder, RunWhoseManifestSaysWritingIsMissingEvenWithItsMetrics) {
  std::vector<CampaignRun> runs = writeForestCampaign();
  std::filesystem::remove_all(runs[2].run_dir);
  {  // a run killed after writing metrics.json: its manifest still says "writing"
    OutputFolder claimed = OutputFolder::at(runs[2].run_dir, /*force=*/false, "run folder");
    writeRunMetrics(runs[2].run_dir + "/metrics.json", forestRun(2));
  }
  ASSERT_FALSE(isCompleteOutputFolder(runs[2].run_dir));
  const CampaignResults r = mergeCampaign(runs);
  const CampaignCell* radvio = r.find("forest1", "", "radvio");
  ASSERT_TRUE(radvio);
  EXPECT_EQ(radvio->completed, 2);
  EXPECT_EQ(radvio->missing, 2);
  EXPECT_NEAR(radvio->metric("ape_m")->mean, 0.15, 1e-12);
  for (const CampaignRow& row : r.rows) {
    if (row.index == 2) {
      EXPECT_EQ(row.status, "missing");
      EXPECT_NE(row.reason.find("manifest.txt does not say the run finished"), std::string::npos)
          << row.reason;
    }
  }
}

TEST_F(CampaignFolder, MalformedMetricsJsonIsAnErrorNamingTheFile) {
  std::vector<CampaignRun> runs = writeForestCampaign();
  std::ofstream(runs[1].run_dir + "/metrics.json") << "{\"scenario\": \"forest1\",";
  try {
    mergeCampaign(runs);
    FAIL() << "a truncated metrics.json was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(runs[1].run_dir + "/metrics.json"), std::string::npos)
        << e.what();
  }
}

TEST(CampaignRows, RefuseAnUnknownStatus) {
  CampaignRow row;
  row.configuration = "radvio";
  row.status = "done";
  EXPECT_THROW(campaignFromRows({row}), std::invalid_argument);
}

// tools/check_campaign_stats.py recomputes every statistic and comparison from campaign.csv on its
// own (the t quantile from the closed-form t distribution) and agrees with campaign.json; a
// campaign.json with one changed CI is caught.
TEST_F(CampaignFolder, IndependentScriptRecomputesTheStatisticsFromTheCsv) {
  const std::string python = systemPython();
  const std::string script = std::string(RVIO_SOURCE_DIR) + "/tools/check_campaign_stats.py";
  const std::string out = (dir_ / "out").string();
  writeCampaignResults(mergeCampaign(writeForestCampaign()), out);
  const rvio::process::ProcessResult agree = runPlotScript(script, out, python);
  EXPECT_EQ(agree.exit_code, 0) << agree.output;
  EXPECT_NE(agree.output.find("0 mismatches"), std::string::npos) << agree.output;

  auto json = parseJson(readFile(out + "/campaign.json"), "campaign.json");
  for (auto& cell : json["statistics"]) {
    if (cell["configuration"] == "vio") {
      cell["metrics"]["ape_m"]["ci95_high"] = cell["metrics"]["ape_m"]["ci95_high"].get<double>() * 1.001;
    }
  }
  std::ofstream(out + "/campaign.json") << dumpJson(json);
  const rvio::process::ProcessResult differ = runPlotScript(script, out, python);
  EXPECT_EQ(differ.exit_code, 1) << differ.output;
  EXPECT_NE(differ.output.find("forest1 / vio: ape_m.ci95_high"), std::string::npos)
      << differ.output;
}

// Each run's NEES of radvio 1, 2, 3 and of vio 4, 5 (failed: left out), 6 at t = 0 and 0.6 s.
void writeNees(const std::vector<CampaignRun>& runs) {
  for (int i = 0; i < 3; ++i) {
    for (const auto& [name, value] :
         std::vector<std::pair<std::string, double>>{{"radvio", 1.0 + i}, {"vio", 4.0 + i}}) {
      writeNeesCsv(runs[i].run_dir + "/" + name + "_nees.csv",
                   {{0, value, 2 * value, 3.0}, {600'000'000, value, value, value}});
    }
  }
}

TEST_F(CampaignFolder, NeesIsAveragedOverTheRunsThatDidNotFail) {
  const std::vector<CampaignRun> runs = writeForestCampaign();
  writeNees(runs);
  const CampaignResults r = mergeCampaign(runs);
  ASSERT_EQ(r.nees.size(), 2u);  // vio, radvio (rrxio wrote none)
  EXPECT_EQ(r.nees[0].configuration, "vio");
  EXPECT_EQ(r.nees[0].runs, 2);
  ASSERT_EQ(r.nees[0].over_time.size(), 2u);
  EXPECT_NEAR(r.nees[0].over_time[0].pos, 5.0, 1e-12);  // (4 + 6)/2
  EXPECT_EQ(r.nees[1].configuration, "radvio");
  EXPECT_NEAR(r.nees[1].over_time[0].att, 4.0, 1e-12);  // (2 + 4 + 6)/3
  EXPECT_EQ(r.nees[1].over_time[1].t_s, 0.5);
  const std::string out = (dir_ / "out").string();
  writeCampaignResults(r, out);
  const std::string csv = readFile(out + "/campaign_nees.csv");
  EXPECT_NE(csv.find("\nforest1,,radvio,0,3,2,4,3,"), std::string::npos) << csv;
  EXPECT_NE(readFile(out + "/campaign.md").find("| forest1 | RadVIO | 3 | 2.00 | 3.00 | 2.50 |"),
            std::string::npos)
      << readFile(out + "/campaign.md");
}

TEST_F(CampaignFolder, PlotScriptWritesTheBoxPlotsAndFailureRates) {
  if (!pythonHasModule(systemPython(), "matplotlib")) GTEST_SKIP() << "python3-matplotlib missing";
  const std::string out = (dir_ / "out").string();
  const std::vector<CampaignRun> runs = writeForestCampaign();
  writeNees(runs);
  writeCampaignResults(mergeCampaign(runs), out);
  const rvio::process::ProcessResult r =
      runPlotScript(std::string(RVIO_SOURCE_DIR) + "/tools/plot_campaign.py", out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"campaign_boxplots.png", "campaign_failures.png", "campaign_nees.png"}) {
    EXPECT_GT(std::filesystem::file_size(out + "/figures/" + name), 10000u) << name;
  }
  const rvio::process::ProcessResult missing =
      runPlotScript(std::string(RVIO_SOURCE_DIR) + "/tools/plot_campaign.py", out + "/nope");
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
}
