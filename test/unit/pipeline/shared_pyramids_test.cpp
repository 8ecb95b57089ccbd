// SharedPyramids: one pyramid object per image (stamp, buffer, levels) for every configuration of
// a run, built once even when the configurations' threads ask at the same time.
#include "rvio/sim/pipeline/shared_pyramids.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

using rvio::Image;
using rvio::sim::SharedPyramids;

namespace {
Image noise(rvio::TimeNs t, unsigned seed) {
  cv::Mat gray(120, 160, CV_8UC1);
  cv::theRNG().state = seed;
  cv::randu(gray, 0, 255);
  return Image{t, gray};
}
}  // namespace

TEST(SharedPyramids, OnePyramidPerImageAndLevelsBuiltFromThatImage) {
  SharedPyramids share(4);
  const Image a = noise(100, 1), b = noise(200, 2);
  const auto pa = share.get(a, 3);
  EXPECT_EQ(share.get(a, 3), pa);
  EXPECT_EQ(share.get(Image{a.t_ns, a.gray}, 3), pa);  // another message sharing the pixels
  EXPECT_EQ(pa->numLevels(), 3);
  EXPECT_EQ(pa->level(0).data, a.gray.data);
  const cv::Mat expected = [&] {
    rvio::estimator::vision::ImagePyramid own;
    own.build(a.gray, 3);
    return own.level(2).clone();
  }();
  EXPECT_EQ(cv::norm(pa->level(2), expected, cv::NORM_INF), 0.0);
  EXPECT_NE(share.get(a, 2), pa);                              // other levels
  EXPECT_NE(share.get(b, 3), pa);                              // other image
  EXPECT_NE(share.get(Image{a.t_ns, a.gray.clone()}, 3), pa);  // same stamp, other buffer
  EXPECT_EQ(share.built(), 4u);
  // beyond `keep` images back it is built again (a new object, the same pixels)
  for (int k = 0; k < 4; ++k) share.get(noise(300 + k, 3 + k), 3);
  const auto again = share.get(a, 3);
  EXPECT_NE(again, pa);
  EXPECT_EQ(cv::norm(again->level(2), expected, cv::NORM_INF), 0.0);
}

TEST(SharedPyramids, ThreadsAskingForOneImageGetOneBuild) {
  SharedPyramids share;
  std::vector<Image> images;
  for (int k = 0; k < 20; ++k) images.push_back(noise(k, 10 + k));
  std::vector<std::vector<const void*>> got(4);
  std::vector<std::thread> threads;
  for (int w = 0; w < 4; ++w) {
    threads.emplace_back([&, w] {
      for (const Image& im : images) got[w].push_back(share.get(im, 4).get());
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(share.built(), images.size());
  for (int w = 1; w < 4; ++w) EXPECT_EQ(got[w], got[0]);
}
