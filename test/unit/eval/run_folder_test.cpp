// Output folders (run_folder.h, docs/run-folders.md): folder names, a run folder always inside
// --out, never written over a folder holding what we did not write, an earlier complete run
// replaced only with force and then only the files its manifest lists, an incomplete run replaced.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rvio/eval/run_folder.h"
#include "support/files.h"

using namespace rvio::eval;
namespace fs = std::filesystem;

namespace {

const std::string kTmp = std::string(RVIO_TEST_TMP_DIR) + "/run_folder";

std::string freshDir(const std::string& name) {
  const std::string dir = kTmp + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeText(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

/// The message of claiming parent/name ("claimed" if it was).
std::string claimError(const std::string& parent, const std::string& name, bool force = false) {
  try {
    OutputFolder::inside(parent, name, force);
  } catch (const OutputFolderError& e) {
    return e.what();
  }
  return "claimed";
}

// A finished run of ours in parent/name: two files and a sub-folder.
void completeRun(const std::string& parent, const std::string& name) {
  OutputFolder f = OutputFolder::inside(parent, name, true);
  writeText(f.path() + "/rio.tum", "1 0 0 0 0 0 0 1\n");
  writeText(f.path() + "/vio.tum", "1 0 0 0 0 0 0 1\n");
  writeText(f.path() + "/groundtruth_at_stamps/rio.tum", "1 0 0 0 0 0 0 1\n");
  f.complete();
}

}  // namespace

TEST(FolderName, AllowsLettersDigitsUnderscoreDashAndInnerDots) {
  const std::vector<std::string> names = {"forest1", "a", "pipeline_short_speed_mps_4.5", "A-b_9",
                                          std::string(kMaxFolderNameLength, 'x')};
  for (const std::string& name : names) {
    EXPECT_EQ(folderNameProblem(name), "") << name;
  }
}

TEST(FolderName, RefusesPathsDotsEmptyAndLongNamesSayingWhatIsAllowed) {
  for (const std::string name : {"..", ".", "../../x", "a/b", ".hidden", "a b", "a\\b", "ü"}) {
    EXPECT_NE(folderNameProblem(name).find("letters, digits"), std::string::npos) << name;
  }
  EXPECT_NE(folderNameProblem("").find("must not be empty"), std::string::npos);
  EXPECT_EQ(folderNameProblem(std::string(40000, 'a')),
            "is 40000 characters long; a folder name has 1..64");
}

TEST(OutputFolder, NeverResolvesOutsideItsParent) {
  const std::string out = freshDir("escape");
  EXPECT_NE(claimError(out, "../x").find("run folder name must be a folder name"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(kTmp + "/x"));
  // a symbolic link inside --out pointing elsewhere is not followed
  fs::create_directories(kTmp + "/escape_target");
  fs::create_directory_symlink(kTmp + "/escape_target", out + "/link");
  EXPECT_NE(claimError(out, "link").find("outside"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(kTmp + "/escape_target"));
}

TEST(OutputFolder, AParentGivenWithATrailingSlashOrDotsIsTheSameParent) {
  const std::string out = freshDir("slash");
  for (const std::string parent : {out + "/", out + "/./", out + "/../slash", out + "/new/"}) {
    EXPECT_EQ(claimError(parent, "r" + std::to_string(parent.size())), "claimed") << parent;
  }
}

TEST(OutputFolder, AnAbsentOrEmptyFolderIsClaimedAndMarkedWritingThenComplete) {
  const std::string out = freshDir("fresh");
  fs::create_directories(out + "/empty");
  for (const std::string name : {"absent", "empty"}) {
    OutputFolder f = OutputFolder::inside(out, name, false);
    EXPECT_EQ(f.replaced(), FolderState::kEmpty);
    EXPECT_EQ(folderState(f.path()), FolderState::kIncomplete) << "writing is not complete";
    writeText(f.path() + "/a.tum", "x");
    f.complete();
    EXPECT_EQ(folderState(f.path()), FolderState::kComplete);
    EXPECT_TRUE(isCompleteOutputFolder(f.path()));
  }
  EXPECT_EQ(rvio::test_support::readFile(out + "/absent/manifest.txt"),
            "radvio output folder (docs/run-folders.md)\nfile a.tum\nstate: complete\n");
}

TEST(OutputFolder, AFolderHoldingFilesWeDidNotWriteIsRefusedEvenWithForceAndKept) {
  const std::string out = freshDir("foreign");
  writeText(out + "/euroc/imu0/data.csv", "precious");
  for (bool force : {false, true}) {
    EXPECT_NE(claimError(out, "euroc", force).find("no radvio run listed as its own ('imu0'"),
              std::string::npos);
  }
  EXPECT_EQ(rvio::test_support::readFile(out + "/euroc/imu0/data.csv"), "precious");
  EXPECT_FALSE(fs::exists(out + "/euroc/manifest.txt"));
  // a manifest.txt that is not ours is not a licence to remove anything
  writeText(out + "/other/manifest.txt", "my own notes\n");
  EXPECT_NE(claimError(out, "other", true).find("refused"), std::string::npos);
  EXPECT_EQ(rvio::test_support::readFile(out + "/other/manifest.txt"), "my own notes\n");
  EXPECT_EQ(folderState(out + "/other"), FolderState::kForeign);
}

TEST(OutputFolder, AnEarlierCompleteRunIsRefusedWithoutForce) {
  const std::string out = freshDir("again");
  completeRun(out, "forest1");
  EXPECT_NE(claimError(out, "forest1").find("holds an earlier complete run (3 files"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/forest1/vio.tum"));
}

TEST(OutputFolder, ForceRemovesExactlyTheListedFilesSoNoOldOutputIsMixedIn) {
  const std::string out = freshDir("force");
  completeRun(out, "forest1");
  OutputFolder f = OutputFolder::inside(out, "forest1", true);
  EXPECT_EQ(f.replaced(), FolderState::kComplete);
  EXPECT_FALSE(fs::exists(out + "/forest1/vio.tum"));  // a rio-only rerun keeps no old vio.tum
  EXPECT_FALSE(fs::exists(out + "/forest1/groundtruth_at_stamps"));
  EXPECT_EQ(folderState(f.path()), FolderState::kIncomplete);
}

TEST(OutputFolder, ForceRefusesAndRemovesNothingWhenTheFolderAlsoHoldsOtherFiles) {
  const std::string out = freshDir("mixed");
  completeRun(out, "forest1");
  writeText(out + "/forest1/notes.txt", "mine");
  writeText(out + "/forest1/groundtruth_at_stamps/mine.tum", "mine");
  const std::string e = claimError(out, "forest1", true);
  EXPECT_NE(e.find("2 entries it did not write ('groundtruth_at_stamps/mine.tum', 'notes.txt')"),
            std::string::npos)
      << e;
  EXPECT_TRUE(fs::exists(out + "/forest1/rio.tum"));
  EXPECT_TRUE(fs::exists(out + "/forest1/notes.txt"));
  EXPECT_EQ(folderState(out + "/forest1"), FolderState::kForeign);
}

TEST(OutputFolder, AManifestEntryOutsideTheFolderIsNotOurs) {
  const std::string out = freshDir("manifest_escape");
  writeText(kTmp + "/manifest_escape_victim.txt", "keep");
  writeText(out + "/r/manifest.txt",
            "radvio output folder (docs/run-folders.md)\nfile ../../manifest_escape_victim.txt\n"
            "state: complete\n");
  EXPECT_NE(claimError(out, "r", true).find("refused"), std::string::npos);
  EXPECT_TRUE(fs::exists(kTmp + "/manifest_escape_victim.txt"));
}

TEST(OutputFolder, AnIncompleteRunOfOursIsReplacedWithoutForce) {
  const std::string out = freshDir("crashed");
  {
    OutputFolder f = OutputFolder::inside(out, "forest1", false);
    writeText(f.path() + "/rio.tum", "half");
    writeText(f.path() + "/features/vio/1.png", "half");
  }  // a crash: never completed
  OutputFolder f = OutputFolder::inside(out, "forest1", false);
  EXPECT_EQ(f.replaced(), FolderState::kIncomplete);
  EXPECT_FALSE(fs::exists(out + "/forest1/rio.tum"));
  EXPECT_FALSE(fs::exists(out + "/forest1/features"));
}

TEST(OutputFolder, AFolderAnotherClaimHoldsIsRefused) {
  const std::string out = freshDir("busy");
  OutputFolder first = OutputFolder::inside(out, "forest1", false);
  EXPECT_NE(claimError(out, "forest1", true).find("another radvio process is writing"),
            std::string::npos);
}

TEST(OutputFolder, AFileInPlaceOfTheFolderIsRefused) {
  const std::string out = freshDir("file");
  writeText(out + "/forest1", "a file");
  EXPECT_NE(claimError(out, "forest1", true).find("is a file, not a folder"), std::string::npos);
  EXPECT_EQ(rvio::test_support::readFile(out + "/forest1"), "a file");
}
