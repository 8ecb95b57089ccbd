// Gaussian image pyramid (cv::pyrDown) with the level <-> level-0 pixel mapping.
#pragma once

#include <Eigen/Core>
#include <any>
#include <array>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace rvio::estimator::vision {

/// The most pyramid levels any vision component supports (the default is 4).
inline constexpr int kMaxPyramidLevels = 6;

/// A pyramid of 8-bit grayscale images; level 0 is the input image, level l+1 = pyrDown(level l).
///
/// Pixel coordinates follow OpenCV (centre of the top-left pixel at (0, 0)). cv::pyrDown centres
/// level-(l+1) pixel i on level-l pixel 2i, so a level-l pixel u_l maps to level 0 as
///   u_0 = offset_l + 2^l u_l,      u_l = (u_0 - offset_l) / 2^l,
/// with offset_l = 0 for pyrDown. The offsets are tracked per level so that another down-sampler
/// (e.g. a 2x2 box, offset 0.5 per step) could be substituted without touching the callers.
class ImagePyramid {
 public:
  ImagePyramid() = default;

  /// Builds `num_levels` levels from `gray` (CV_8UC1, not empty; the data is shallow-copied for
  /// level 0). Throws std::invalid_argument on a wrong type, an empty image, or num_levels outside
  /// [1, kMaxPyramidLevels].
  void build(const cv::Mat& gray, int num_levels);

  int numLevels() const { return num_levels_; }
  bool empty() const { return num_levels_ == 0; }
  const cv::Mat& level(int l) const { return levels_[l]; }

  /// Scale of level l relative to level 0: 0.5^l (a level-0 shift d moves level l by scale(l) d).
  static double scale(int l) { return 1.0 / static_cast<double>(1 << l); }

  /// Level-0 pixel -> level-l pixel.
  Eigen::Vector2d toLevel(const Eigen::Vector2d& pixel0, int l) const {
    return (pixel0 - offsets_[l]) * scale(l);
  }
  /// Level-l pixel -> level-0 pixel.
  Eigen::Vector2d toLevel0(const Eigen::Vector2d& pixel_l, int l) const {
    return offsets_[l] + pixel_l * static_cast<double>(1 << l);
  }

  /// The FAST corners of level l: cv::FAST(level(l), corners, threshold, nonmax suppression on),
  /// computed on the first call for (l, threshold) and kept until the next build(). A pyramid
  /// shared by several estimators (one image, several configurations) so detects once.
  /// Thread-safe; copies of the pyramid share what was computed.
  const std::vector<cv::KeyPoint>& fastCorners(int l, int threshold) const;

  /// A value derived from this pyramid alone, `make()`, computed on the first call for `key` and
  /// kept until the next build(), shared like fastCorners (e.g. the scored detection candidates
  /// of several estimators with the same detector options). `key` must name everything besides
  /// the pyramid that the value depends on, and one key one type T (else std::bad_any_cast).
  /// Thread-safe: concurrent callers of one key wait for a single make(), which may itself use
  /// the memo for other keys; if make() throws, the next call tries again.
  template <class T, class Make>
  const T& memo(const std::string& key, Make&& make) const {
    return std::any_cast<const T&>(memoSlot(key, [&] { return std::any(T(make())); }));
  }

 private:
  struct Memo;
  const std::any& memoSlot(const std::string& key, const std::function<std::any()>& make) const;
  std::shared_ptr<Memo> memo_;
  int num_levels_ = 0;
  std::array<cv::Mat, kMaxPyramidLevels> levels_;
  std::array<Eigen::Vector2d, kMaxPyramidLevels> offsets_{};
};

}  // namespace rvio::estimator::vision
