// Calibration mistakes users of other estimators report, as regression tests of the dataset
// reader: zero IMU noise densities from a converted calibration (OpenVINS #418: the filter then
// diverges), a quaternion that is not Hamilton [x, y, z, w] of unit norm (ROVIO #62, #70, #195:
// JPL vs Hamilton, scalar first), an extrinsic that is not a rigid transform (Kalibr PR #162:
// exporter confusion). Each is refused, naming the file and key. What the files cannot show (a
// unit scalar-first quaternion, T_imu_cam given for T_cam_imu) is in docs/datasets.md, "Checks".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/dataset_fixture.h"

namespace rvio::sim {
namespace {

namespace fs = std::filesystem;

std::string freshDataset(const std::string& name) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/reported_calibrations/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  test_support::writeSmallDataset(dir);
  return dir;
}

// In the file at `path`, replaces the text from `from` up to (not including) the next `until`
// with `with` (the test fails if either is not there).
void replaceInFile(const std::string& path, const std::string& from, const std::string& until,
                   const std::string& with) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  std::string s = text.str();
  const size_t at = s.find(from);
  const size_t end = at == std::string::npos ? at : s.find(until, at);
  ASSERT_NE(end, std::string::npos) << path << " has no '" << from << "...':\n" << s;
  s.replace(at, end - at, with);
  std::ofstream(path) << s;
}

std::string readError(const std::string& dir) {
  try {
    DatasetReader reader(dir);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ReportedCalibrations, ZeroImuNoiseDensitiesAreRefused) {
  for (const char* key : {"gyroscope_noise_density", "accelerometer_noise_density"}) {
    const std::string dir = freshDataset(std::string("zero_") + key);
    replaceInFile(dir + "/imu0/imu.yaml", std::string(key) + ": ", "\n", std::string(key) + ": 0");
    const std::string e = readError(dir);
    EXPECT_NE(e.find("imu0/imu.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(std::string("'imu0.") + key + "' must be a number > 0"), std::string::npos)
        << e;
  }
}

TEST(ReportedCalibrations, AQuaternionOfAnotherConventionThatIsNotUnitIsRefused) {
  const std::string dir = freshDataset("quaternion");
  // four numbers of norm 2 (a hand-typed "w first" with w doubled)
  replaceInFile(dir + "/radar0/radar.yaml", "q_BR_xyzw: ", "\n", "q_BR_xyzw: [2, 0, 0, 0]");
  const std::string e = readError(dir);
  EXPECT_NE(e.find("radar0/radar.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a unit quaternion [x, y, z, w]"), std::string::npos) << e;
}

TEST(ReportedCalibrations, AnExtrinsicThatIsNotARigidTransformIsRefused) {
  const std::string dir = freshDataset("transform");
  // a mirrored rotation (det −1) in place of the matrix rows
  replaceInFile(dir + "/cam0/camchain.yaml", "T_cam_imu:", "timeshift_cam_imu",
                "T_cam_imu: [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n  ");
  const std::string e = readError(dir);
  EXPECT_NE(e.find("cam0/camchain.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a 4x4 rigid transform"), std::string::npos) << e;
}

}  // namespace
}  // namespace rvio::sim
