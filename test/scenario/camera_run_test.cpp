// `radvio sim --save-images --preview` end to end on short camera scenarios: the image folder,
// its stamps, the Kalibr camchain and the contact sheet; FAST corners per condition.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;

fs::path runSim(const std::string& scenario) {
  const fs::path out = fs::path(RVIO_TEST_TMP_DIR) / "camera_runs";
  const auto run = rvio::test_support::radvio(
      {"sim", std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/" + scenario + ".yaml", "--out",
       out.string(), "--save-images", "--preview", "--force"});
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return out / scenario;
}

std::vector<std::string> imageNames(const fs::path& run) {
  std::vector<std::string> names;
  std::ifstream csv(run / "cam0.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "#timestamp [ns],filename,exposure_ms,gain_db");
  while (std::getline(csv, line)) {
    const size_t a = line.find(','), b = line.find(',', a + 1);
    names.push_back(line.substr(a + 1, b - a - 1));
  }
  return names;
}

double meanFast(const fs::path& run, const std::vector<std::string>& names) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < names.size(); i += 10, ++n) {
    std::vector<cv::KeyPoint> kps;
    cv::FAST(cv::imread((run / "cam0" / names[i]).string(), cv::IMREAD_GRAYSCALE), kps, 20, true);
    sum += kps.size();
  }
  return n ? sum / n : 0;
}

TEST(CameraRun, ForestDarkAndFogRunsWriteImagesStampsCamchainAndPreview) {
  std::map<std::string, double> fast;
  for (const std::string s : {"camera_forest", "camera_dark", "camera_fog"}) {
    const fs::path run = runSim(s);
    const std::vector<std::string> names = imageNames(run);
    ASSERT_EQ(names.size(), 160u) << s;  // 8 s at 20 Hz
    EXPECT_EQ(names.front(), "50000000.png");
    EXPECT_EQ(names.back(), "8000000000.png");
    for (const auto& n : names) ASSERT_TRUE(fs::exists(run / "cam0" / n)) << n;
    const cv::Mat first = cv::imread((run / "cam0" / names.front()).string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(first.type(), CV_8UC1);
    EXPECT_EQ(first.cols, 360);
    const YAML::Node chain = YAML::LoadFile((run / "camchain.yaml").string());
    EXPECT_EQ(chain["cam0"]["resolution"][0].as<int>(), 360);
    EXPECT_EQ(chain["cam0"]["T_cam_imu"].size(), 4u);
    const cv::Mat preview = cv::imread((run / "preview.png").string(), cv::IMREAD_GRAYSCALE);
    EXPECT_GT(preview.cols, 1000) << s;
    fast[s] = meanFast(run, names);
    std::printf("%s: mean FAST corners (threshold 20) per frame at 360x270: %.0f\n", s.c_str(),
                fast[s]);
  }
  EXPECT_GT(fast["camera_forest"], 100);
  EXPECT_LT(fast["camera_fog"], 0.5 * fast["camera_forest"]);
  EXPECT_LT(fast["camera_dark"], 0.5 * fast["camera_forest"]);
}

}  // namespace
