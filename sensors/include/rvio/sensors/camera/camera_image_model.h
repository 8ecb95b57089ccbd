// The camera's image formation after the renderer, as pure functions of images (no MuJoCo):
//   rendered 8-bit gray -> radiance r in [0, 1] -> fog (Koschmieder, from depth) -> average of
//   sub-frames (motion blur) -> exposure, gain, shot and read noise -> 8-bit image.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "rvio/core/messages.h"
#include "rvio/sensors/camera/camera_settings.h"
#include "rvio/core/random.h"

namespace rvio::sensors {

/// 8-bit gray (CV_8UC1) -> radiance, CV_32FC1 in [0, 1].
cv::Mat toRadiance(const cv::Mat& gray8);

/// Range (distance from the optical centre, m) of each pixel from its z-depth (CV_32FC1, m, along
/// the optical axis; +inf where nothing was hit): d = z * sqrt(1 + x² + y²), x = (u - cx) / fx.
cv::Mat rangeFromDepth(const cv::Mat& depth_z_m, const PinholeIntrinsics& k);
/// The factors sqrt(1 + x² + y²) of every pixel (range = z-depth * factor), to compute once.
cv::Mat rayLengthFactors(const PinholeIntrinsics& k);

/// Paints pixels of infinite range (open sky) with radiance `level`.
void fillSky(cv::Mat& radiance, const cv::Mat& range_m, double level);

/// Koschmieder's law in place: r = r e^{-βd} + A (1 - e^{-βd}) with β = 3.912 / visibility and d
/// the range of the pixel (infinite range: pure airlight A). No-op when fog is disabled.
void applyDepthFog(cv::Mat& radiance, const cv::Mat& range_m, const FogSettings& fog);

/// Mean of equally weighted sub-frame radiances (motion blur across the exposure window).
cv::Mat averageFrames(const std::vector<cv::Mat>& radiances);

/// Exposes a radiance image (see ExposureSettings for the model). Noise for frame `frame_index`
/// comes from `rng` keyed by (frame, pixel): the same seed gives the same bits. The noise of each
/// pixel is a zero-mean, unit-variance Irwin-Hall(4) variate scaled to the shot + read std.
cv::Mat exposeImage(const cv::Mat& radiance, const ExposureSettings& exposure,
                    const RandomStream& rng, uint64_t frame_index);

}  // namespace rvio::sensors
