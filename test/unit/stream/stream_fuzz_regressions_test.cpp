// Tests for the dataset parsers on every input a fuzz target once failed on
// (test/data/fuzz_regressions/<target>/, fuzz/inputs/stream_input.h).
#include <gtest/gtest.h>

#include "../../fuzz/inputs/stream_input.h"
#include "support/fuzz_regressions.h"

using rvio::fuzz::CsvFile;
using rvio::fuzz::YamlFile;
using rvio::test_support::fuzzRegressionInputs;
using rvio::test_support::readFile;

namespace {

template <class File>
struct Target {
  const char* name;
  File file;
};
template <class File>
std::string nameOf(const testing::TestParamInfo<Target<File>>& info) {
  return info.param.name;
}

class CsvFuzzRegressions : public testing::TestWithParam<Target<CsvFile>> {};
class YamlFuzzRegressions : public testing::TestWithParam<Target<YamlFile>> {};

}  // namespace

TEST_P(CsvFuzzRegressions, EveryInputIsAcceptedOrRefusedCleanly) {
  for (const std::string& path : fuzzRegressionInputs(GetParam().name)) {
    SCOPED_TRACE(path);
    EXPECT_NO_THROW(rvio::fuzz::csvInput(GetParam().file, readFile(path)));
  }
}

TEST_P(YamlFuzzRegressions, EveryInputIsAcceptedOrRefusedCleanly) {
  for (const std::string& path : fuzzRegressionInputs(GetParam().name)) {
    SCOPED_TRACE(path);
    EXPECT_NO_THROW(rvio::fuzz::yamlInput(GetParam().file, readFile(path)));
  }
}

INSTANTIATE_TEST_SUITE_P(FuzzRegressions,
                         CsvFuzzRegressions,
                         testing::Values(Target<CsvFile>{"imu_csv", CsvFile::kImu},
                                         Target<CsvFile>{"camera_csv", CsvFile::kCamera},
                                         Target<CsvFile>{"radar_csv", CsvFile::kRadar},
                                         Target<CsvFile>{"groundtruth_csv", CsvFile::kGroundTruth}),
                         nameOf<CsvFile>);
INSTANTIATE_TEST_SUITE_P(FuzzRegressions,
                         YamlFuzzRegressions,
                         testing::Values(Target<YamlFile>{"camchain_yaml", YamlFile::kCamchain},
                                         Target<YamlFile>{"imu_yaml", YamlFile::kImu},
                                         Target<YamlFile>{"radar_yaml", YamlFile::kRadar},
                                         Target<YamlFile>{"dataset_yaml", YamlFile::kDataset}),
                         nameOf<YamlFile>);

TEST(FuzzRegressions, CamchainResolutionOutOfIntRangeIsRefused) {
  const auto inputs = fuzzRegressionInputs("camchain_yaml");
  ASSERT_FALSE(inputs.empty());
  rvio::PinholeIntrinsics k;
  rvio::SensorExtrinsics T_BC;
  try {
    rvio::sim::dataset::parseCamchain(readFile(inputs[0]), "camchain.yaml", k, T_BC);
    ADD_FAILURE() << "accepted";
  } catch (const rvio::sim::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("'cam0.resolution' expected [width, height] in whole "
                                         "pixels, each in [1, 32768]"),
              std::string::npos)
        << e.what();
  }
}

TEST(FuzzRegressions, PngInputs) {
  const auto inputs = fuzzRegressionInputs("png");
  ASSERT_FALSE(inputs.empty());
  for (const std::string& path : inputs) {
    SCOPED_TRACE(path);
    const std::string bytes = readFile(path);
    EXPECT_NO_THROW(
        rvio::fuzz::pngInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
  }
}

TEST(FuzzRegressions, APngHeaderAskingForMoreThanItsDataIsRefusedBeforeAllocating) {
  rvio::sim::dataset::GrayPngDecoder decoder;
  for (const char* name : {"header_1gib_data_64b.bin", "rgb_header_2gpx_to_opencv.bin"}) {
    const std::string bytes =
        readFile(std::string(RVIO_SOURCE_DIR) + "/test/data/fuzz_regressions/png/" + name);
    ASSERT_GT(bytes.size(), 1u);
    std::string why;
    const cv::Mat image =
        decoder.decode(reinterpret_cast<const uint8_t*>(bytes.data()) + 1, bytes.size() - 1, why);
    EXPECT_TRUE(image.empty());
    EXPECT_TRUE(why.find("has an unsupported size") == 0 ||
                why.find("cannot be decoded: image data too short") == 0)
        << name << ": " << why;
  }
}
