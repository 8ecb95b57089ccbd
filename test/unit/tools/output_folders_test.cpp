// The commands' output folders (docs/run-folders.md) end to end: a run folder never outside
// --out, never over a folder holding what radvio did not write (record would have erased a
// dataset), an earlier run refused without --force and replaced whole with it (no old vio.tum left
// beside a rio-only rerun).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/dataset_fixture.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::test_support::radvio;
using rvio::test_support::readFile;

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/output_folders";
const std::string kShort = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/short.yaml";

std::string freshDir(const std::string& name) {
  const std::string dir = kTmp + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace

TEST(OutputFolders, ReplayNamesThatLeaveOutAreRefusedAndNothingIsWrittenOutside) {
  const std::string root = freshDir("escape");
  const std::string data = root + "/resting";
  rvio::sim::test_support::writeRestingDataset(data, 0.3);
  const std::string out = root + "/a/b/out";
  auto r = radvio({"replay", data, "--configs", "imu", "--no-figures", "--out", out, "--name",
                   "../../x"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--name must be a folder name of letters, digits"), std::string::npos)
      << r.output;
  // the same name in the dataset's dataset.yaml
  const std::string yaml = readFile(data + "/dataset.yaml");
  ASSERT_NE(yaml.find("name: resting"), std::string::npos) << yaml;
  std::ofstream(data + "/dataset.yaml") << replaceAll(yaml, "name: resting", "name: ../../x");
  r = radvio({"replay", data, "--configs", "imu", "--no-figures", "--out", out});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("dataset.yaml: name must be a folder name"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--name NAME gives another"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(root + "/a/x"));
  EXPECT_FALSE(fs::exists(root + "/a/b/x"));
}

TEST(OutputFolders, AReplayIntoTheDatasetFolderItselfIsRefusedAndTheDatasetKept) {
  const std::string root = freshDir("into_dataset");
  const std::string data = root + "/resting";
  rvio::sim::test_support::writeRestingDataset(data, 0.3);
  const std::string imu = readFile(data + "/imu0/data.csv");
  for (const char* force : {"--no-figures", "--force"}) {
    const auto r =
        radvio({"replay", data, "--configs", "imu", "--no-figures", force, "--out", root});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("already holds files no radvio run listed as its own"),
              std::string::npos) << r.output;
  }
  EXPECT_EQ(readFile(data + "/imu0/data.csv"), imu);
}

TEST(OutputFolders, ARerunIsRefusedWithoutForceAndWithItLeavesNoOldOutputBehind) {
  const std::string root = freshDir("rerun");
  const std::string data = root + "/resting";
  rvio::sim::test_support::writeRestingDataset(data, 0.3);
  const std::string out = root + "/runs";
  auto r = radvio({"replay", data, "--configs", "imu,rio", "--no-figures", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out + "/resting/rio.tum"));
  EXPECT_NE(readFile(out + "/resting/manifest.txt").find("file rio.tum\n"), std::string::npos);
  EXPECT_NE(readFile(out + "/resting/manifest.txt").find("state: complete"), std::string::npos);

  r = radvio({"replay", data, "--configs", "imu", "--no-figures", "--out", out});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("holds an earlier complete run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force replaces it"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out + "/resting/rio.tum"));

  std::ofstream(out + "/resting/notes.txt") << "mine";
  r = radvio({"replay", data, "--configs", "imu", "--no-figures", "--force", "--out", out});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("1 entries it did not write ('notes.txt')"), std::string::npos)
      << r.output;
  fs::remove(out + "/resting/notes.txt");

  r = radvio({"replay", data, "--configs", "imu", "--no-figures", "--force", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/resting/imu.tum"));
  EXPECT_FALSE(fs::exists(out + "/resting/rio.tum")) << "the earlier run's file mixed in";
  EXPECT_FALSE(fs::exists(out + "/resting/groundtruth_at_stamps/rio.tum"));
}

TEST(OutputFolders, RecordNeverWritesOverAFolderItDidNotWrite) {
  const std::string root = freshDir("record");
  const std::string euroc = root + "/MH_01_easy";
  fs::create_directories(euroc + "/mav0/imu0");
  std::ofstream(euroc + "/mav0/imu0/data.csv") << "precious";
  fs::create_directories(euroc + "/imu0");
  std::ofstream(euroc + "/imu0/data.csv") << "precious";
  for (const char* force : {"--seed=1", "--force"}) {
    const auto r = radvio({"record", kShort, "--out", euroc, force});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("already holds files no radvio run listed as its own"),
              std::string::npos) << r.output;
  }
  EXPECT_EQ(readFile(euroc + "/imu0/data.csv"), "precious");
  EXPECT_EQ(readFile(euroc + "/mav0/imu0/data.csv"), "precious");

  // its own recording: refused again without --force, replaced with it
  const std::string ds = root + "/short_ds";
  auto r = radvio({"record", kShort, "--out", ds});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(ds + "/imu0/data.csv"));
  r = radvio({"record", kShort, "--out", ds});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("holds an earlier complete run"), std::string::npos) << r.output;
  r = radvio({"record", kShort, "--out", ds, "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(readFile(ds + "/manifest.txt").find("file imu0/data.csv\n"), std::string::npos);
}

TEST(OutputFolders, SimOverAnEarlierRunIsRefusedWithoutForce) {
  const std::string out = freshDir("sim");
  auto r = radvio({"sim", kShort, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = radvio({"sim", kShort, "--out", out});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("short: the run folder holds an earlier complete run"),
            std::string::npos) << r.output;
  r = radvio({"sim", kShort, "--out", out, "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
}
