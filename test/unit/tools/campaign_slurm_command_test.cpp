// `radvio campaign --executor slurm --dry-run`, `--status` and the option checks, without a
// cluster and without flying (test/cluster/ submits to a real Slurm).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/files.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::test_support::radvio;
using rvio::test_support::readFile;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/campaign_slurm_command";

std::string campaignFile() {
  fs::create_directories(kTmp);
  const std::string file = kTmp + "/six.yaml";
  const std::string data = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/";
  std::ofstream(file) << "name: six\nscenarios: [" << data << "short.yaml, " << data
                      << "pipeline_short.yaml]\nseeds: 3\nduration_s: 2\n"
                         "configurations: [rio, radvio]\n";
  return file;
}

TEST(CampaignSlurmCommand, DryRunWritesTheScriptsAndSubmitsNothing) {
  const std::string file = campaignFile(), out = kTmp + "/dry";
  fs::remove_all(out);
  const auto r = radvio({"campaign",
                         file,
                         "--out",
                         out,
                         "--executor",
                         "slurm",
                         "--partition",
                         "gpu",
                         "--max-parallel",
                         "3",
                         "--time-limit",
                         "20",
                         "--sbatch-arg=--mem=2G",
                         "--sbatch-arg",
                         "--qos=low",
                         "--seeds",
                         "2",
                         "--dry-run"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 of 4 runs as a Slurm array (--array=0-3%3)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("dry run, nothing submitted"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/slurm/jobs.csv"));
  EXPECT_TRUE(fs::exists(out + "/runs.csv"));
  const std::string array = readFile(out + "/slurm/array.sbatch");
  const std::vector<std::string> lines = {
      "#SBATCH --array=0-3%3\n",
      "#SBATCH --partition=gpu\n",
      "#SBATCH --time=20\n",
      "#SBATCH --mem=2G\n",
      "#SBATCH --qos=low\n",
      "#SBATCH --output=" + out + "/logs/slurm-%A_%a.out\n",
      "#SBATCH --chdir=" + fs::current_path().string() + "\n",
      " campaign " + file + " --out " + out +
          " --only \"$SLURM_ARRAY_TASK_ID\" --seeds 2 --seed-base 1\n"};
  for (const std::string& line : lines) {
    EXPECT_NE(array.find(line), std::string::npos) << line << " not in\n" << array;
  }
  // the program is this build's, by absolute path
  EXPECT_NE(array.find("exec " + fs::path(RVIO_RADVIO_EXE).string() + " campaign"),
            std::string::npos)
      << array;
  EXPECT_NE(readFile(out + "/slurm/merge.sbatch").find(" --merge --seeds 2 --seed-base 1\n"),
            std::string::npos);
  // --check: the merge job checks the expected outcomes (exit 3 when not met)
  const auto c = radvio({"campaign",
                         file,
                         "--out",
                         out,
                         "--executor",
                         "slurm",
                         "--seeds",
                         "2",
                         "--check",
                         "--dry-run"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_NE(
      readFile(out + "/slurm/merge.sbatch").find(" --merge --seeds 2 --seed-base 1 --check\n"),
      std::string::npos);
  EXPECT_EQ(readFile(out + "/slurm/array.sbatch").find("--check"), std::string::npos);
  // nothing flew: every run missing
  const auto s = radvio({"campaign", file, "--out", out, "--seeds", "2", "--status"});
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_NE(s.output.find("4 runs: 0 done, 0 running, 0 pending, 0 failed, 4 missing\n"
                          "missing: 0-3 (never started, not queued)\n"),
            std::string::npos)
      << s.output;
}

TEST(CampaignSlurmCommand, OptionsThatDoNotGoTogetherAreUsageErrors) {
  const std::string file = campaignFile(), out = kTmp + "/usage";
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--dry-run"}, "--dry-run needs --executor slurm"},
      {{"--max-parallel", "2"}, "--max-parallel needs --executor slurm"},
      {{"--resume"}, "--resume needs --executor slurm"},
      {{"--executor", "slurm", "--only", "1"}, "--only K flies one run here"},
      {{"--merge", "--status"}, "--merge merges here"},
      {{"--executor", "pbs"}, "--executor"},
  };
  for (const auto& [extra, message] : cases) {
    std::vector<std::string> args = {"campaign", file, "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = radvio(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(out + "/runs"));
}

}  // namespace
