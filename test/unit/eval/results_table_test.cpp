#include "rvio/eval/results_table.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rvio/process/process.h"

using namespace rvio::eval;

namespace {

ConfigurationMetrics ok(const std::string& name,
                        double ape,
                        double rpe,
                        double drift,
                        std::optional<double> all_pairs = std::nullopt) {
  ConfigurationMetrics c;
  c.name = name;
  c.ape_m = ape;
  c.rpe10_m = rpe;
  c.drift_cm_per_m = drift;
  c.return_to_start_cm_per_m = drift + 1.0;
  c.rpe10_all_pairs_m = all_pairs;
  return c;
}

ConfigurationMetrics failed(const std::string& name, const std::string& why) {
  ConfigurationMetrics c = ok(name, 9, 9, 9);  // kept for diagnosis, must not show
  c.failed = true;
  c.failure_reason = why;
  return c;
}

RunMetrics run(const std::string& scenario, double length, std::vector<ConfigurationMetrics> c) {
  RunMetrics r;
  r.scenario = scenario;
  r.length_m = length;
  r.duration_s = length / 3.0;
  r.real_time_factor = 1.25;
  r.configurations = std::move(c);
  return r;
}

std::vector<RunMetrics> fixtureRuns() {
  RunMetrics fog = run("indoor_fog1",
                       65.4,
                       {ok("rio", 0.5, 0.05, 0.2),
                        failed("vio", "no estimated pose"),
                        ok("radvio", 0.6, 0.04, 0.3),
                        failed("rrxio", "diverged")});
  fog.drift_variant = "return_to_start";
  ConfigurationMetrics no_rpe = ok("vio", 3.931, 0.3401, 0.242);
  no_rpe.rpe10_m.reset();
  return {
      run("forest1",
          190.4,
          {ok("rio", 2.311, 0.128, 0.506, 0.2),
           ok("vio", 0.722, 0.214, 0.312, 0.1),
           ok("radvio", 0.744, 0.068, 0.3114, 0.05),
           ok("rrxio", 1.335, 0.105, 0.187, 0.05)}),
      fog,
      run("field1",
          1263.0,
          {failed("rio", "diverged: speed 61.0 m/s > bound 50.0 m/s at t=3.000 s"),
           no_rpe,
           ok("radvio", 1.834, 0.291, 0.097)}),  // rrxio not run
  };
}

std::string lineStarting(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(start, 0) == 0) return line;
  }
  return "(no line starting with '" + start + "')";
}

}  // namespace

TEST(ResultsTable, PaperLayoutBoldFailureAndDash) {
  const ResultsTable t = formatResultsTable(fixtureRuns());
  EXPECT_EQ(
      lineStarting(t.markdown, "| Sequence |"),
      "| Sequence | Length [m] | APE RIO | APE VIO | APE RadVIO | APE RRxIO | RPE RIO | RPE VIO "
      "| RPE RadVIO | RPE RRxIO | Drift RIO | Drift VIO | Drift RadVIO | Drift RRxIO |");
  // the best of each group bold; 0.311 (RadVIO drift 0.3114) is not the best drift (0.187)
  EXPECT_EQ(
      lineStarting(t.markdown, "| forest1 |"),
      "| forest1 | 190 | 2.311 | **0.722** | 0.744 | 1.335 | 0.128 | 0.214 | **0.068** | 0.105 "
      "| 0.506 | 0.312 | 0.311 | **0.187** |");
  // failed configurations are ×; the fog loop shows the return-to-start drift and is marked †
  EXPECT_EQ(lineStarting(t.markdown, "| indoor_fog1 † |"),
            "| indoor_fog1 † | 65 | **0.500** | × | 0.600 | × | 0.050 | × | **0.040** | × "
            "| **1.200** | × | 1.300 | × |");
  // − for a metric that cannot be computed and for a configuration that did not run
  EXPECT_EQ(lineStarting(t.markdown, "| field1 |"),
            "| field1 | 1263 | × | 3.931 | **1.834** | − | × | − | **0.291** | − | × | 0.242 "
            "| **0.097** | − |");
  // all-pairs RPE, labelled, ties share the bold
  EXPECT_NE(t.markdown.find("## RPE over 10 m, all pairs (pairs from the estimate, ±1 m"),
            std::string::npos);
  EXPECT_EQ(lineStarting(t.markdown, "| forest1 | 0.200"),
            "| forest1 | 0.200 | 0.100 | **0.050** | **0.050** |");
  EXPECT_EQ(lineStarting(t.markdown, "| field1 | 1263.0"), "| field1 | 1263.0 | 421.0 | 1.25 |");
  EXPECT_NE(t.markdown.find("- field1 / rio: diverged: speed 61.0 m/s"), std::string::npos);

  EXPECT_EQ(lineStarting(t.csv, "Sequence,"),
            "Sequence,Length [m],APE RIO [m],APE VIO [m],APE RadVIO [m],APE RRxIO [m],RPE RIO [m],"
            "RPE VIO [m],RPE RadVIO [m],RPE RRxIO [m],Drift RIO [cm/m],Drift VIO [cm/m],"
            "Drift RadVIO [cm/m],Drift RRxIO [cm/m],RPE all-pairs RIO [m],RPE all-pairs VIO [m],"
            "RPE all-pairs RadVIO [m],RPE all-pairs RRxIO [m],Duration [s],Real-time factor");
  EXPECT_EQ(lineStarting(t.csv, "field1,"),
            "field1,1263,×,3.931,1.834,−,×,−,0.291,−,×,0.242,0.097,−,×,−,−,−,421.0,1.25");
}

TEST(ResultsTable, WrittenFromRunFoldersByTheCommand) {
  const std::filesystem::path root = std::filesystem::path(RVIO_TEST_TMP_DIR) / "table_cmd";
  std::filesystem::remove_all(root);
  std::vector<std::string> args = {RVIO_RADVIO_EXE, "table"};
  for (const RunMetrics& r : fixtureRuns()) {
    std::filesystem::create_directories(root / r.scenario);
    writeRunMetrics((root / r.scenario / "metrics.json").string(), r);
    args.push_back((root / r.scenario).string());
  }
  args.push_back("--keep-order");
  args.push_back("--out");
  args.push_back((root / "out").string());
  const rvio::process::ProcessResult p = rvio::process::runProcess(args);
  ASSERT_EQ(p.exit_code, 0) << p.output;
  std::ifstream md(root / "out" / "results.md"), csv(root / "out" / "results.csv");
  std::stringstream md_text, csv_text;
  md_text << md.rdbuf();
  csv_text << csv.rdbuf();
  const ResultsTable want = formatResultsTable(fixtureRuns());
  EXPECT_EQ(md_text.str(), want.markdown);
  EXPECT_EQ(csv_text.str(), want.csv);

  const rvio::process::ProcessResult missing =
      rvio::process::runProcess({RVIO_RADVIO_EXE, "table", (root / "nope").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("nope: no such run folder or metrics.json file"), std::string::npos)
      << missing.output;
  std::filesystem::create_directories(root / "empty_run");
  const rvio::process::ProcessResult empty =
      rvio::process::runProcess({RVIO_RADVIO_EXE, "table", (root / "empty_run").string()});
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.output.find("empty_run/metrics.json: not found"), std::string::npos)
      << empty.output;
}

TEST(ResultsTable, PaperRowOrder) {
  std::vector<RunMetrics> runs;
  for (const char* name : {"field2", "extra_b", "forest1", "indoor_fog1", "extra_a", "forest4"}) {
    runs.push_back(run(name, 1.0, {}));
  }
  std::vector<std::string> got;
  for (const RunMetrics& r : inPaperOrder(runs)) got.push_back(r.scenario);
  const std::vector<std::string> want = {
      "forest1", "forest4", "indoor_fog1", "field2", "extra_b", "extra_a"};
  EXPECT_EQ(got, want);
}
