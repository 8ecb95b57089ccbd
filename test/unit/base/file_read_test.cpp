// Tests for rvio/core/file_read.h: the bounded read every parser of a user file goes through.
#include "rvio/core/file_read.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

const std::string kDir = std::string(RVIO_TEST_TMP_DIR) + "/file_read_test";

std::string write(const std::string& name, const std::string& text) {
  fs::create_directories(kDir);
  const std::string path = kDir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string problemOf(const std::string& path, const rvio::FileKind& kind = rvio::kSettingsFile) {
  try {
    rvio::readFile(path, kind);
  } catch (const rvio::FileReadError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": " + e.problem());
    return e.problem();
  }
  return "";
}

}  // namespace

TEST(FileRead, ReadsARegularFileWhole) {
  const std::string text("a: 1\n\0b", 7);
  EXPECT_EQ(rvio::readFile(write("whole.yaml", text), rvio::kSettingsFile), text);
  EXPECT_EQ(rvio::readFile(write("empty.yaml", ""), rvio::kSettingsFile), "");
}

TEST(FileRead, RefusesADirectoryNamingIt) {
  fs::create_directories(kDir + "/a_dir.yaml");
  EXPECT_EQ(problemOf(kDir + "/a_dir.yaml"), "is a directory, not a file");
}

TEST(FileRead, RefusesADeviceWithoutReadingIt) {
  EXPECT_EQ(problemOf("/dev/zero"), "is not a regular file (a device, FIFO or socket)");
}

TEST(FileRead, RefusesAFifoWithoutBlocking) {
  const std::string path = kDir + "/fifo";
  fs::create_directories(kDir);
  fs::remove(path);
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  EXPECT_EQ(problemOf(path), "is not a regular file (a device, FIFO or socket)");
}

TEST(FileRead, RefusesAMissingFile) {
  EXPECT_EQ(problemOf(kDir + "/missing.yaml"), "does not exist");
  EXPECT_EQ(problemOf(kDir + "/no_dir/missing.yaml"), "does not exist");
}

TEST(FileRead, RefusesAFileOverTheLimitOfItsKind) {
  const rvio::FileKind tiny{"test", rvio::kMiB};
  const std::string path = write("big.txt", std::string(rvio::kMiB + 1, 'x'));
  EXPECT_EQ(problemOf(path, tiny), "is 1.0 MiB, more than the 1 MiB a test file may hold");
  EXPECT_EQ(problemOf(write("fits.txt", std::string(rvio::kMiB, 'x')), tiny), "");
}
