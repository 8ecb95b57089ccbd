// Tests for eval/src/trajectory.cpp: the TUM file format, its round trip and its errors.
#include "rvio/eval/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace rvio::eval;

TEST(Tum, RoundTrip) {
  Trajectory t;
  for (int i = 0; i < 5; ++i) {
    StampedPose p;
    p.t_ns = 1'000'000'000LL * i + 123456789;
    p.p_IB_I = Eigen::Vector3d(i * 0.5, -i, 2.0 + i * 1e-6);
    p.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    t.push_back(p);
  }
  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/roundtrip.tum";
  writeTum(path, t);
  const Trajectory r = readTum(path);
  ASSERT_EQ(r.size(), t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(r[i].t_ns, t[i].t_ns);
    EXPECT_LT((r[i].p_IB_I - t[i].p_IB_I).norm(), 1e-8);
    EXPECT_LT(r[i].q_IB.angularDistance(t[i].q_IB), 1e-8);
  }
}

TEST(Tum, MalformedRowNamesLine) {
  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/bad.tum";
  std::ofstream(path) << "# header\n0.0 0 0 0 0 0 0 1\n0.1 0 0 0 0 0 1\n";
  try {
    readTum(path);
    FAIL() << "accepted a 7-column row";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.tum:3"), std::string::npos) << e.what();
  }
}

namespace {
std::string tumError(const std::string& name, const std::string& text,
                     NonFiniteValues non_finite = NonFiniteValues::kReject) {
  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/" + name;
  std::ofstream(path) << text;
  try {
    readTum(path, non_finite);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    return what.substr(what.rfind('/') + 1);
  }
  return "accepted";
}
}  // namespace

TEST(Tum, BadFilesGetClearErrors) {
  EXPECT_EQ(tumError("words.tum", "0 0 0 0 0 0 0 1\n1 0 zero 0 0 0 0 1\n"),
            "words.tum:2: column 3 'zero' is not a number");
  EXPECT_EQ(tumError("nine.tum", "0 0 0 0 0 0 0 1 7\n"),
            "nine.tum:1: expected 8 numbers 't tx ty tz qx qy qz qw', got 9 columns");
  EXPECT_EQ(tumError("back.tum", "1 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n"),
            "back.tum:2: timestamps must increase strictly");
  EXPECT_EQ(tumError("quat.tum", "0 0 0 0 0 0 0 2\n"), "quat.tum:1: quaternion is not unit length");
  EXPECT_EQ(tumError("nan.tum", "0 0 0 0 0 0 0 1\n1 nan 0 0 0 0 0 1\n"),
            "nan.tum:2: non-finite value");
  EXPECT_EQ(tumError("nant.tum", "nan 0 0 0 0 0 0 1\n", NonFiniteValues::kAccept),
            "nant.tum:1: non-finite timestamp");
  const std::string missing = std::string(RVIO_TEST_TMP_DIR) + "/does_not_exist.tum";
  EXPECT_THROW(readTum(missing), std::runtime_error);
}

TEST(Tum, NonFinitePosesCanBeAcceptedForClassification) {
  const std::string path = std::string(RVIO_TEST_TMP_DIR) + "/blowup.tum";
  std::ofstream(path) << "0 0 0 0 0 0 0 1\r\n\n  \n1 nan inf 0 0 0 0 1\n";
  const Trajectory t = readTum(path, NonFiniteValues::kAccept);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_TRUE(std::isnan(t[1].p_IB_I.x()));
}

TEST(Tum, ADirectoryOrADeviceIsNamedNotRead) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/a_dir.tum";
  std::filesystem::create_directories(dir);
  for (const auto& [path, problem] :
       {std::pair<std::string, std::string>{dir, "is a directory, not a file"},
        {"/dev/zero", "is not a regular file (a device, FIFO or socket)"},
        {dir + "/missing.tum", "does not exist"}}) {
    try {
      readTum(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), path + ": " + problem);
    }
  }
}

TEST(Tum, StampOutsideTheNanosecondRangeIsRefused) {
  EXPECT_EQ(tumError("far.tum", "1e300 0 0 0 0 0 0 1\n"),
            "far.tum:1: timestamp 1e300 s is out of range (at most 9e9 s from 0: int64 "
            "nanoseconds)");
  EXPECT_EQ(tumError("far_neg.tum", "-9.1e9 0 0 0 0 0 0 1\n"),
            "far_neg.tum:1: timestamp -9.1e9 s is out of range (at most 9e9 s from 0: int64 "
            "nanoseconds)");
  EXPECT_EQ(tumError("near.tum", "-8.9e9 0 0 0 0 0 0 1\n8.9e9 0 0 0 0 0 0 1\n"), "accepted");
}

TEST(Tum, ParsesTextNamedBySource) {
  const Trajectory t = parseTum("# t x y z qx qy qz qw\n1.5 1 2 3 0 0 0 1\n", "text.tum");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].t_ns, 1'500'000'000);
  try {
    parseTum("1 2 3\n", "text.tum");
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("text.tum:1: expected 8 numbers", 0), 0u) << e.what();
  }
}
