// The feature images of `--save-features`: markers from an estimator output (new ids as squares,
// the output's pixel covariance), the caption, and `radvio replay --save-features` writing one
// drawn PNG per processed image of each vision configuration.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rvio/estimator/feature_image.h"
#include "support/dataset_fixture.h"
#include "support/radvio_process.h"

using namespace rvio::estimator;
namespace fs = std::filesystem;

namespace {

EstimatorOutput outputWithFeatures() {
  EstimatorOutput o;
  o.t_ns = 1'250'000'000;
  o.health.features_tracked = 1;
  o.health.features_active = 2;
  o.health.features_failed_alignment = 1;
  FeatureOutput a;
  a.id = 1;
  a.pixel = {40, 30};
  a.pixel_covariance << 4, 0, 0, 1;
  FeatureOutput b;
  b.id = 2;
  b.pixel = {100, 80};
  b.status = vision::TrackStatus::kFailedAlignment;
  o.features = {a, b};
  return o;
}

}  // namespace

TEST(FeatureImage, MarkersComeFromTheOutputAndNewIdsAreSquares) {
  const EstimatorOutput o = outputWithFeatures();
  const std::vector<vision::FeatureMarker> m = featureMarkers(o, {1});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_FALSE(m[0].is_new);
  EXPECT_TRUE(m[1].is_new);
  EXPECT_EQ(m[1].status, vision::TrackStatus::kFailedAlignment);
  EXPECT_EQ(m[0].pixel, Vec2(40, 30));
  EXPECT_EQ(m[0].pixel_covariance(0, 0), 4.0);
  EXPECT_EQ(featureCaption(o, 1), "t 1.25 s  tracked 1/2  new 1  failed 1");
}

TEST(FeatureImage, DrawerRemembersIdsBetweenImages) {
  const cv::Mat gray(120, 160, CV_8UC1, cv::Scalar(90));
  FeatureImageDrawer drawer;
  const EstimatorOutput o = outputWithFeatures();
  const cv::Mat first = drawer.draw(gray, o);
  const cv::Mat second = drawer.draw(gray, o);
  ASSERT_EQ(first.type(), CV_8UC3);
  ASSERT_EQ(first.size(), gray.size());
  // feature 1 is tracked (green centre) in both; the first image drew it as new (blue)
  EXPECT_EQ(second.at<cv::Vec3b>(30, 40), cv::Vec3b(0, 220, 0));
  EXPECT_EQ(first.at<cv::Vec3b>(30, 40), cv::Vec3b(255, 128, 0));
  EXPECT_THROW(drawer.draw(cv::Mat(), o), std::invalid_argument);
}

namespace {

// A resting rig looking at a static textured image: features are detected and tracked.
void writeTexturedRestingDataset(const std::string& dir, double seconds) {
  rvio::sim::DatasetCalibration c = rvio::sim::test_support::calibration();
  c.camera->width = 160;
  c.camera->height = 120;
  c.camera->fx = c.camera->fy = 100.0;
  c.camera->cx = 79.5;
  c.camera->cy = 59.5;
  rvio::sim::DatasetInfo info;
  info.name = "textured";
  info.duration_s = seconds;
  cv::Mat texture(120, 160, CV_8UC1);
  cv::RNG rng(5);
  rng.fill(texture, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 1.5);
  cv::normalize(texture, texture, 0, 255, cv::NORM_MINMAX);
  rvio::sim::DatasetWriter w(dir, info, c);
  for (int k = 0; k * 5e-3 <= seconds + 1e-9; ++k) {
    rvio::ImuSample s;
    s.t_ns = k * 5'000'000LL;
    s.acc_B = {0.0, 0.0, 9.81};
    w.onImu(s);
    if (k % 10 == 0) w.onImage(rvio::Image{s.t_ns, texture.clone()});
    rvio::sim::GroundTruthState g;
    g.t_ns = s.t_ns;
    g.p_IB_I = {k * 1e-4, 0, 0};
    w.addGroundTruth(g);
  }
  w.finish();
}

}  // namespace

TEST(FeatureImage, ReplaySaveFeaturesWritesOneDrawnImagePerProcessedImage) {
  const std::string root = std::string(RVIO_TEST_TMP_DIR) + "/feature_image_replay";
  fs::remove_all(root);
  writeTexturedRestingDataset(root + "/textured", 1.0);
  const auto r = rvio::test_support::radvio({"replay", root + "/textured", "--configs", "imu,vio",
                                             "--no-figures", "--save-features", "--out",
                                             root + "/out"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string dir = root + "/out/textured/features/vio";
  ASSERT_TRUE(fs::is_directory(dir)) << r.output;
  EXPECT_FALSE(fs::exists(root + "/out/textured/features/imu"));  // no vision, no images
  int files = 0, coloured = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    const cv::Mat img = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(img.type(), CV_8UC3) << e.path();
    ASSERT_EQ(img.cols, 160);
    // markers are coloured (B, G, R not all equal) on the gray image
    std::vector<cv::Mat> ch;
    cv::split(img, ch);
    coloured += cv::countNonZero(ch[0] != ch[1]) > 0 ? 1 : 0;
  }
  // images at 0, 50, ..., 1000 ms; the one at t = 0 comes with the first IMU sample (before init)
  EXPECT_GE(files, 19);
  EXPECT_LE(files, 21);
  EXPECT_EQ(coloured, files);
  // without the flag nothing is drawn
  const auto plain = rvio::test_support::radvio(
      {"replay", root + "/textured", "--configs", "vio", "--no-figures", "--out", root + "/plain"});
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_FALSE(fs::exists(root + "/plain/textured/features"));
}
