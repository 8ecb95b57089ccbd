// Micro-benchmark of the vision front end at 720x540: pyramid, detection, patch extraction,
// photometric reduction, patch error, alignment, and an estimate of the per-frame vision cost of
// the filter (25 features x IEKF iterations). Prints ms of thread CPU time (the machine is shared,
// so wall time would include preemption); build Release for meaningful figures.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "rvio/estimator/vision/feature_detector.h"
#include "rvio/estimator/vision/patch_alignment.h"
#include "rvio/estimator/vision/photometric.h"

using namespace rvio::estimator::vision;

namespace {

double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// Seeded smooth random texture: uniform noise blurred, contrast-stretched.
cv::Mat texture(uint64_t seed, const cv::Size& size, double blur_sigma) {
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(), blur_sigma);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  cv::Mat out;
  noise.convertTo(out, CV_8U);
  return out;
}

cv::Mat shifted(const cv::Mat& img, double dx, double dy) {
  cv::Mat out;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::warpAffine(img, out, m, img.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  return out;
}

/// Mean and p99 in ms of `fn` run `reps` times.
template <class Fn>
void timeIt(const char* name, int reps, Fn&& fn, double per = 1.0) {
  std::vector<double> ms;
  ms.reserve(reps);
  for (int r = 0; r < reps; ++r) {
    const double t0 = cpuMs();
    fn();
    ms.push_back((cpuMs() - t0) / per);
  }
  std::sort(ms.begin(), ms.end());
  double sum = 0.0;
  for (double v : ms) sum += v;
  std::printf("%-44s mean %8.4f ms   p99 %8.4f ms\n",
              name,
              sum / reps,
              ms[std::min<size_t>(ms.size() - 1, static_cast<size_t>(0.99 * ms.size()))]);
}

}  // namespace

int main() {
  const cv::Mat ref_img = texture(1, cv::Size(720, 540), 2.0);
  const cv::Mat cur_img = shifted(ref_img, 0.7, -0.4);
  ImagePyramid ref, cur;
  ref.build(ref_img, 4);
  cur.build(cur_img, 4);
  const Eigen::Matrix2d id = Eigen::Matrix2d::Identity();

  std::printf("vision front end, 720x540, 4 levels, %dx%d patches, update levels 1-2\n",
              kPatchSize,
              kPatchSize);
  timeIt("pyramid build (4 levels)", 200, [&] { cur.build(cur_img, 4); });

  std::vector<DetectedFeature> feats;
  std::size_t num_candidates = 0;  // NOLINT
  timeIt("detectCandidates (FAST 5, levels 1-2, score)", 20, [&] {
    num_candidates = detectCandidates(ref).size();
  });
  timeIt("detectFeatures (+ bucketing, 25 new)", 20, [&] { feats = detectFeatures(ref, {}, 25); });
  std::printf("  %zu candidates, %zu selected\n", num_candidates, feats.size());
  if (feats.empty()) return 1;

  const int n = static_cast<int>(feats.size());
  volatile double sink = 0.0;
  timeIt(
      "MultilevelPatch::extract (levels 0-2), each",
      200,
      [&] {
        for (const auto& f : feats)
          sink = sink + MultilevelPatch::extract(cur, f.pixel, 2).score(1, 2);
      },
      n);
  timeIt(
      "reducePhotometric (levels 1-2), each",
      500,
      [&] {
        for (const auto& f : feats)
          sink = sink + reducePhotometric(cur, f.patch, f.pixel, id).b_red.x();
      },
      n);
  timeIt(
      "patchError (levels 1-2), each",
      500,
      [&] {
        for (const auto& f : feats)
          sink = sink + patchError(cur, f.patch, f.pixel, id, 1, 2).value_or(0);
      },
      n);
  timeIt(
      "alignPatch (coarse to fine), each",
      200,
      [&] {
        for (const auto& f : feats) sink = sink + alignPatch(cur, f.patch, f.pixel, id).pixel.x();
      },
      n);

  // what the filter does per frame: pyramid; per feature ~4 IEKF iterations (one reduction
  // each), the patch-error check and the 4-probe discriminativeness test; a patch refresh
  timeIt("per frame: 25 features x (4 reductions + checks)", 100, [&] {
    cur.build(cur_img, 4);
    for (const auto& f : feats) {
      for (int it = 0; it < 4; ++it)
        sink = sink + reducePhotometric(cur, f.patch, f.pixel, id).b_red.x();
      sink = sink + patchError(cur, f.patch, f.pixel, id, 1, 2).value_or(0);
      const std::vector<Eigen::Vector2d> probes = {f.pixel + Eigen::Vector2d(7, 0),
                                                   f.pixel - Eigen::Vector2d(7, 0),
                                                   f.pixel + Eigen::Vector2d(0, 7),
                                                   f.pixel - Eigen::Vector2d(0, 7)};
      sink = sink + isDiscriminative(cur, f.patch, f.pixel, id, probes, 1, 2);
      sink = sink + MultilevelPatch::extract(cur, f.pixel, 2).score(1, 2);
    }
  });
  timeIt("per frame with re-detection (+ detectFeatures)", 20, [&] {
    cur.build(cur_img, 4);
    sink = sink + detectFeatures(cur, {}, 25).size();
  });
  return 0;
}
