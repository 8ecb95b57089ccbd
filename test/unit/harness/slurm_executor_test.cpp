// Tests for harness/slurm_executor.cpp without a cluster: the --array value, the scripts, the
// squeue parsing, the per-run state from folders and queue, the checks before submitting and the
// job record. test/cluster/ runs the same against a real Slurm.
#include "rvio/sim/harness/slurm_executor.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using namespace rvio::sim;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/slurm_executor_test";
const std::string kScenarios = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios";

CampaignPlan sixRuns(const std::string& out, uint64_t seeds = 3) {
  return planCampaign(parseCampaignSpec(
      "name: six\nscenarios: [short.yaml, pipeline_short.yaml]\nseeds: " + std::to_string(seeds) +
          "\nduration_s: 2\nout: " + out + "\n",
      "six.yaml",
      kScenarios));
}

// The message checkSlurmSubmission throws ("" if it does not).
std::string refusal(const CampaignPlan& plan, const SlurmOptions& options, bool dry_run) {
  try {
    checkSlurmSubmission(plan, options, dry_run);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SlurmArraySpec, JoinsRangesAndThrottles) {
  EXPECT_EQ(slurmArraySpec({0, 1, 2, 3, 4, 5}, 2), "0-5%2");
  EXPECT_EQ(slurmArraySpec({1, 4, 7}, 2), "1,4,7%2");
  EXPECT_EQ(slurmArraySpec({1, 2, 3, 7, 9, 10}, 0), "1-3,7,9-10");
  EXPECT_EQ(slurmArraySpec({5}, 0), "5");
}

TEST(SlurmScripts, ArrayTaskRunsItsIndexAndMergeRunsMerge) {
  const SlurmTask task{"/data/my campaign's.yaml",
                       "/shared/c",
                       "/opt/rvio/radvio",
                       {"--seeds", "3", "--seed-base", "1"},
                       "/home/u"};
  SlurmOptions o;
  o.partition = "short";
  o.max_parallel = 4;
  o.time_limit_min = 30;
  o.sbatch_args = {"--mem=4G"};
  const std::string a = slurmArrayScript("mc", task, o, {0, 1, 2, 3, 4, 5});
  EXPECT_EQ(a.rfind("#!/bin/bash\n", 0), 0u) << a;
  for (const char* line :
       {"#SBATCH --job-name=rvio-mc\n",
        "#SBATCH --array=0-5%4\n",
        "#SBATCH --output=/shared/c/logs/slurm-%A_%a.out\n",
        "#SBATCH --error=/shared/c/logs/slurm-%A_%a.err\n",
        "#SBATCH --chdir=/home/u\n",
        "#SBATCH --partition=short\n",
        "#SBATCH --time=30\n",
        "#SBATCH --mem=4G\n",
        "exec /opt/rvio/radvio campaign '/data/my campaign'\\''s.yaml' --out /shared/c --only "
        "\"$SLURM_ARRAY_TASK_ID\" --seeds 3 --seed-base 1\n"}) {
    EXPECT_NE(a.find(line), std::string::npos) << line << "\nin\n" << a;
  }
  const std::string m = slurmMergeScript("mc", task, o);
  EXPECT_EQ(m.find("--array"), std::string::npos) << m;
  EXPECT_NE(m.find("#SBATCH --output=/shared/c/logs/slurm-merge-%j.out\n"), std::string::npos);
  EXPECT_NE(m.find(" --out /shared/c --merge --seeds 3"), std::string::npos) << m;
  // no partition, time or throttle: no line for them
  const std::string plain = slurmArrayScript("mc", task, {}, {1, 4});
  EXPECT_NE(plain.find("#SBATCH --array=1,4\n"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("--partition"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("--time"), std::string::npos) << plain;
}

TEST(SlurmQueue, ParsesIndexAndStateRunningWins) {
  const auto q = parseSqueue("0 RUNNING\n2 PENDING\nN/A PENDING\n3 COMPLETING\n2 RUNNING\n\n");
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q.at(0), "running");
  EXPECT_EQ(q.at(2), "running");  // an index queued twice (a resubmission) running once
  EXPECT_EQ(q.at(3), "running");
  EXPECT_TRUE(parseSqueue("").empty());
}

TEST(SlurmRunStates, FolderAndQueueGiveFailedMissingPendingRunning) {
  const std::string out = kTmp + "/states";
  fs::remove_all(out);
  const CampaignPlan plan = sixRuns(out);
  ASSERT_EQ(plan.runs.size(), 6u);
  fs::create_directories(plan.runs[1].run_dir);  // a killed task: a folder without its marker
  fs::create_directories(plan.runs[2].run_dir);  // queued again
  // a task killed before radvio run made the folder: only its config written
  fs::create_directories(fs::path(runConfigFile(out, plan.runs[4])).parent_path());
  std::ofstream(runConfigFile(out, plan.runs[4])) << plan.runs[4].config_yaml;
  const auto s = slurmRunStates(plan, "fp", {{2, "pending"}, {3, "running"}});
  const std::vector<SlurmRunState> want = {SlurmRunState::kMissing,
                                           SlurmRunState::kFailed,
                                           SlurmRunState::kPending,
                                           SlurmRunState::kRunning,
                                           SlurmRunState::kFailed,
                                           SlurmRunState::kMissing};
  EXPECT_EQ(s, want);
  // results, but the marker of another program: not done
  fs::create_directories(plan.runs[5].run_dir);
  std::ofstream(plan.runs[5].run_dir + "/metrics.json") << "{}";
  fs::create_directories(fs::path(runMarkerFile(out, plan.runs[5])).parent_path());
  std::ofstream(runMarkerFile(out, plan.runs[5])) << "complete: of another program\n";
  EXPECT_EQ(slurmRunStates(plan, "fp", {})[5], SlurmRunState::kFailed);
  EXPECT_STREQ(slurmRunStateName(SlurmRunState::kMissing), "missing");
}

TEST(SlurmSubmission, BadInputIsOneLineBeforeSubmitting) {
  const std::string out = kTmp + "/submit";
  fs::remove_all(out);
  const CampaignPlan plan = sixRuns(out);
  EXPECT_EQ(refusal(plan, {}, true), "");
  SlurmOptions bad_arg;
  bad_arg.sbatch_args = {"mem 4G"};
  EXPECT_NE(refusal(plan, bad_arg, true).find("--sbatch-arg 'mem 4G': give one sbatch option"),
            std::string::npos);
  // no sbatch on PATH
  const std::string path = getenv("PATH");
  setenv("PATH", (kTmp + "/empty").c_str(), 1);
  const std::string no_sbatch = refusal(plan, {}, false);
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(no_sbatch.rfind("sbatch is not on PATH", 0), 0u) << no_sbatch;
  // a folder that cannot be made
  const std::string unwritable = refusal(sixRuns("/dev/null/campaign"), {}, true);
  EXPECT_EQ(unwritable.rfind("/dev/null/campaign: the campaign folder cannot be written", 0), 0u)
      << unwritable;
  // a folder holding another campaign's run list
  writeCampaignPlan(sixRuns(out, 2));
  const std::string foreign = refusal(plan, {}, true);
  EXPECT_NE(
      foreign.find("runs.csv: the folder holds another campaign's runs (4 runs, not these 6)"),
      std::string::npos)
      << foreign;
  for (const std::string& m : {no_sbatch, unwritable, foreign}) {
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  writeCampaignPlan(plan);  // its own run list is no refusal
  EXPECT_EQ(refusal(plan, {}, true), "");
}

TEST(SlurmJobs, RecordReadsBack) {
  const std::string out = kTmp + "/jobs";
  fs::remove_all(out);
  EXPECT_TRUE(readSlurmJobs(out).empty());
  appendSlurmJob(out, {"array", "41", "1,4,7%2"});
  appendSlurmJob(out, {"merge", "42", ""});
  const auto jobs = readSlurmJobs(out);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].array, "1,4,7%2");
  EXPECT_EQ(jobs[1].kind, "merge");
  EXPECT_EQ(jobs[1].job_id, "42");
}

}  // namespace
