// `radvio campaign --executor slurm` against a real single-node Slurm (tools/cluster/slurm-local,
// Debian slurm-wlm + munge, its own state folder and ports). A 6-run campaign (2 short pipeline
// flights x 3 seeds, cropped to 2 s) is flown by the local executor, then submitted as a job array
// with index 5 cancelled before it runs and index 1 killed (scancel) mid-flight: the merge job
// names both without results, --status says 4 done, 1 failed (1), 1 missing (5), --resume
// resubmits those two alone and the merged campaign.csv equals the local one byte for byte;
// --status then says 6 done. If Slurm cannot start here, the test
// fails with slurm-local's reason: it never skips.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "rvio/process/process.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::process::runProcess;
using rvio::test_support::radvio;
using rvio::test_support::readFile;
using Clock = std::chrono::steady_clock;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/slurm_campaign";
const std::string kSlurmLocal = std::string(RVIO_SOURCE_DIR) + "/tools/cluster/slurm-local";

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The job id of `kind` (array or merge) last recorded in DIR/slurm/jobs.csv.
std::string recordedJob(const std::string& out, const std::string& kind) {
  std::ifstream in(out + "/slurm/jobs.csv");
  std::string line, id;
  while (std::getline(in, line)) {
    if (line.rfind(kind + ",", 0) == 0)
      id = line.substr(kind.size() + 1, line.find(',', kind.size() + 1) - kind.size() - 1);
  }
  return id;
}

// Waits until squeue no longer lists `job` (at most `timeout_s`); false on timeout.
bool waitUntilGone(const std::string& job, double timeout_s) {
  const auto t0 = Clock::now();
  while (secondsSince(t0) < timeout_s) {
    const auto r = runProcess({"squeue", "-h", "-j", job, "-o", "%i %T"});
    if ((r.exit_code == 0 && r.output.find_first_not_of(" \n") == std::string::npos) ||
        r.output.find("Invalid job id") != std::string::npos) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  return false;
}

class SlurmCampaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // its own state folder and ports: never meets another instance on this machine
    state_dir_ = "/tmp/rvio-slurm-test-" + std::to_string(::getpid());
    const int port = 20000 + static_cast<int>(::getpid() % 20000) * 2;
    setenv("RVIO_SLURM_DIR", state_dir_.c_str(), 1);
    setenv("RVIO_SLURM_CTLD_PORT", std::to_string(port).c_str(), 1);
    setenv("RVIO_SLURM_SLURMD_PORT", std::to_string(port + 1).c_str(), 1);
    const auto t0 = Clock::now();
    const auto r = runProcess({kSlurmLocal, "start"});
    start_output_ = r.output;
    started_ = r.exit_code == 0;
    std::printf(
        "slurm-local start: %.1f s, exit %d\n%s", secondsSince(t0), r.exit_code, r.output.c_str());
    setenv("SLURM_CONF", (state_dir_ + "/etc/slurm.conf").c_str(), 1);
  }
  static void TearDownTestSuite() {
    const auto r = runProcess({kSlurmLocal, "stop"});
    std::printf("slurm-local stop: exit %d %s", r.exit_code, r.output.c_str());
    std::error_code ec;
    fs::remove_all(state_dir_, ec);
  }
  void SetUp() override {
    ASSERT_TRUE(started_) << "Slurm did not start on this machine (tools/cluster/slurm-local "
                             "start), so the cluster test cannot run:\n"
                          << start_output_;
  }
  static inline std::string state_dir_, start_output_;
  static inline bool started_ = false;
};

std::string campaignFile() {
  fs::create_directories(kTmp);
  const std::string file = kTmp + "/six.yaml";
  const std::string data = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/";
  std::ofstream(file) << "name: six\nscenarios: [" << data << "short.yaml, " << data
                      << "pipeline_short.yaml]\nseeds: 3\nduration_s: 2\n"
                         "configurations: [rio, radvio]\n";
  return file;
}

TEST_F(SlurmCampaign, ArrayCancelResumeEqualsLocal) {
  const auto t_all = Clock::now();
  const std::string file = campaignFile();
  const std::string local = kTmp + "/local", slurm = kTmp + "/slurm";
  fs::remove_all(local);
  fs::remove_all(slurm);

  // the local executor's result, the reference
  auto t0 = Clock::now();
  auto r = radvio({"campaign", file, "--out", local, "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double local_s = secondsSince(t0);
  const std::string local_csv = readFile(local + "/campaign.csv");
  ASSERT_EQ(std::count(local_csv.begin(), local_csv.end(), '\n'), 1 + 6 * 2) << local_csv;

  // bad input: one line, exit 1, nothing submitted
  r = radvio({"campaign", file, "--out", slurm, "--executor", "slurm", "--partition", "nope"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--partition nope: no such partition"), std::string::npos) << r.output;
  r = runProcess({"env",
                  "PATH=/nonexistent",
                  RVIO_RADVIO_EXE,
                  "campaign",
                  file,
                  "--out",
                  slurm,
                  "--executor",
                  "slurm"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("sbatch is not on PATH"), std::string::npos) << r.output;
  r = radvio({"campaign", file, "--out", "/dev/null/six", "--executor", "slurm"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the campaign folder cannot be written"), std::string::npos) << r.output;
  const std::string other = kTmp + "/other.yaml";
  std::ofstream(other) << "name: other\nscenarios: [" << RVIO_SOURCE_DIR
                       << "/test/data/scenarios/short.yaml]\nseeds: 2\nduration_s: 2\n";
  r = radvio({"campaign", other, "--out", local, "--executor", "slurm"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the folder holds another campaign's runs"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(slurm + "/slurm/jobs.csv"));

  // the array, with index 5 cancelled while it waits behind the %2 throttle
  t0 = Clock::now();
  r = radvio({"campaign",
              file,
              "--out",
              slurm,
              "--executor",
              "slurm",
              "--partition",
              "local",
              "--max-parallel",
              "2",
              "--time-limit",
              "10"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--array=0-5%2"), std::string::npos) << r.output;
  const std::string array = recordedJob(slurm, "array"), merge = recordedJob(slurm, "merge");
  ASSERT_FALSE(array.empty()) << r.output;
  ASSERT_FALSE(merge.empty()) << r.output;
  EXPECT_NE(r.output.find("squeue -j " + array + "," + merge), std::string::npos) << r.output;
  auto c = runProcess({"scancel", array + "_5"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  // index 1 (short_s2) killed mid-flight: its task writes the run's config just before the
  // flight (radvio run makes the run folder only as it ends)
  const std::string killed = slurm + "/configs/short_s2.yaml";
  const auto t_wait = Clock::now();
  while (!fs::exists(killed) && secondsSince(t_wait) < 60) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(fs::exists(killed)) << "task 1 did not start in 60 s";
  r = radvio({"campaign", file, "--out", slurm, "--status"});
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output,
                                m,
                                std::regex("6 runs: (\\d) done, (\\d) running, (\\d) pending, 0 "
                                           "failed, 1 missing\n")))
      << r.output;
  EXPECT_GE(std::stoi(m[2]), 1) << r.output;  // task 1 at least
  EXPECT_EQ(std::stoi(m[1]) + std::stoi(m[2]) + std::stoi(m[3]), 5) << r.output;
  c = runProcess({"scancel", array + "_1"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  ASSERT_TRUE(waitUntilGone(merge, 120)) << "the merge job " << merge << " did not end in 120 s";
  const double array_s = secondsSince(t0);
  EXPECT_FALSE(fs::exists(slurm + "/complete/short_s2")) << "task 1 ended before it was cancelled";
  const std::string merge_log = readFile(slurm + "/logs/slurm-merge-" + merge + ".out");
  ASSERT_TRUE(fs::exists(slurm + "/campaign.csv")) << merge_log;
  EXPECT_NE(merge_log.find("2 of 6 runs have no results (1,5)"), std::string::npos) << merge_log;
  EXPECT_NE(readFile(slurm + "/logs/slurm-" + array + "_0.out").find("1 flown (0 failed)"),
            std::string::npos)
      << readFile(slurm + "/logs/slurm-" + array + "_0.out");
  r = radvio({"campaign", file, "--out", slurm, "--status"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("6 runs: 4 done, 0 running, 0 pending, 1 failed, 1 missing"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\nfailed: 1 "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nmissing: 5 "), std::string::npos) << r.output;

  // --resume: indices 1 and 5 alone, and a new merge
  t0 = Clock::now();
  r = radvio({"campaign",
              file,
              "--out",
              slurm,
              "--executor",
              "slurm",
              "--partition",
              "local",
              "--max-parallel",
              "2",
              "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 of 6 runs as a Slurm array (--array=1,5%2)"), std::string::npos)
      << r.output;
  const std::string merge2 = recordedJob(slurm, "merge");
  ASSERT_NE(merge2, merge) << r.output;
  ASSERT_TRUE(waitUntilGone(merge2, 120)) << "the merge job " << merge2 << " did not end in 120 s";
  const double resume_s = secondsSince(t0);
  // campaign.csv holds no clock-measured field (wall times are in the runs' own files): all of it
  EXPECT_EQ(readFile(slurm + "/campaign.csv"), local_csv);
  EXPECT_EQ(readFile(slurm + "/campaign.md"), readFile(local + "/campaign.md"));
  r = radvio({"campaign", file, "--out", slurm, "--status"});
  EXPECT_NE(r.output.find("6 runs: 6 done, 0 running, 0 pending, 0 failed, 0 missing"),
            std::string::npos)
      << r.output;
  r = radvio({"campaign", file, "--out", slurm, "--executor", "slurm", "--resume"});
  EXPECT_NE(r.output.find("nothing resubmitted"), std::string::npos) << r.output;
  std::printf(
      "timing: local executor %.1f s (6 runs, 2 at a time); slurm array+merge %.1f s "
      "(4 runs and a killed one, %%2); resume of 2 runs + merge %.1f s; test %.1f s\n",
      local_s,
      array_s,
      resume_s,
      secondsSince(t_all));
}

}  // namespace
