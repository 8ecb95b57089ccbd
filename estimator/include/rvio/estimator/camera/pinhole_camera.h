// Pinhole camera (no distortion) on bearings: pixel = (fx x/z + cx, fy y/z + cy) for a point or
// bearing (x, y, z) in C (z forward). Pixels follow OpenCV (messages.h PinholeIntrinsics).
#pragma once

#include <optional>

#include "rvio/estimator/math/bearing.h"
#include "rvio/core/messages.h"

namespace rvio::estimator {

class PinholeCamera {
 public:
  PinholeCamera() = default;
  explicit PinholeCamera(const PinholeIntrinsics& k) : k_(k) {}

  const PinholeIntrinsics& intrinsics() const { return k_; }
  int width() const { return k_.width; }
  int height() const { return k_.height; }

  /// Pixel of a direction/point p_C with p_C.z > min_z; nullopt behind the camera. With
  /// `jacobian`, also d pixel / d p_C (2×3):
  ///   [fx/z, 0, −fx x/z²; 0, fy/z, −fy y/z²].
  std::optional<Vec2> project(const Vec3& p_C, Mat23* jacobian = nullptr) const;
  /// Pixel of a bearing and d pixel / d δμ (2×2) = d pixel/d p_C · M.
  std::optional<Vec2> projectBearing(const Bearing& mu,
                                     Eigen::Matrix2d* jacobian = nullptr) const;
  /// The unit bearing of a pixel.
  Vec3 unproject(const Vec2& pixel) const;
  /// True if the pixel is inside the image with `margin` pixels to spare on every side.
  bool inImage(const Vec2& pixel, double margin = 0.0) const;

 private:
  PinholeIntrinsics k_;
  static constexpr double kMinZ = 1e-6;
};

}  // namespace rvio::estimator
