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

/// Koschmieder's law in place with the constant airlight A = fog.airlight (the explicit
/// override; unset: 0): r = r e^{-βd} + A (1 - e^{-βd}) with β = 3.912 / visibility and d the
/// range of the pixel (infinite range: pure airlight A). No-op when fog is disabled.
void applyDepthFog(cv::Mat& radiance, const cv::Mat& range_m, const FogSettings& fog);

/// The light that reaches the fog, as the rendered value of a white Lambertian surface lit by it.
struct FogIllumination {
  double uniform = 0.0;      ///< from all directions alike: ambient light
  double directional = 0.0;  ///< from one direction: headlight, the scene lights' diffuse part
  double sky = 0.0;          ///< radiance of the open sky above the camera (0 under a roof)
};

/// Koschmieder's L_inf, the radiance of a fog of infinite depth, for droplets of single-scattering
/// albedo 1 and an isotropic phase function 1 / 4π: a uniform radiance field gives itself, a
/// directional beam a quarter of what a white surface facing it shows (E / 4π against E / π),
/// the sky's upper hemisphere half of its radiance:  L_inf = uniform + directional / 4 + sky / 2.
double horizonRadiance(const FogIllumination& light);

/// The fog's in-scattered light (depth model): per pixel of range d (infinite: nothing hit)
///   r <- r e^{-βd} + L_inf (1 - e^{-βd}) + G(u, v, d),
/// where G is the single-scattering backscatter of the onboard spotlight, taken at the camera's
/// centre and along its axis. A point s along the pixel's ray, at the angle ψ off the axis, has
/// the irradiance π h(s) with h(s) = I spot(ψ) / (a0 + a2 s²) (what a white surface facing the
/// light shows there, spot(ψ) = cos(ψ)^exponent inside the cutoff, faded out by a smoothstep over
/// the outer fifth of the cone: a real beam's soft edge, where GL's cone on the surfaces is hard;
/// glowSpotFactor); light and view paths are both attenuated by e^{-βs}, so
///   G(u, v, d) = (β I spot(ψ) / 4) ∫_0^d e^{-2βs} / (a0 + a2 s²) ds.
/// The integral is tabulated once in s (steps <= 1 cm, each integrated with 8 midpoint sub-steps),
/// so G costs a table look-up per pixel. The onboard light on the surfaces themselves is attenuated
/// once (e^{-βd}), as the rest of the rendered radiance, not twice.
/// spot(ψ) of the onboard light's glow (FogScattering), ψ in radians off the axis.
double glowSpotFactor(const OnboardLightSettings& onboard, double psi_rad);
inline constexpr double kGlowEdge = 0.2;  ///< the soft edge: this fraction of the cutoff angle

class FogScattering {
 public:
  FogScattering(const FogSettings& fog, const OnboardLightSettings& onboard,
                const PinholeIntrinsics& k);
  /// Applies the fog in place with the horizon radiance L_inf; radiance and range CV_32FC1 of the
  /// intrinsics' size.
  void apply(cv::Mat& radiance, const cv::Mat& range_m, double horizon_radiance) const;
  /// G(u, v, d) of pixel (u, v) at range d (m; +inf: the whole ray).
  double glow(int u, int v, double range_m) const;
  /// ∫_0^d e^{-2βs} / (a0 + a2 s²) ds from the table.
  double glowIntegral(double range_m) const;
  bool hasGlow() const { return !glow_scale_.empty(); }

 private:
  double beta_;
  cv::Mat glow_scale_;          // β I spot(ψ) / 4 per pixel; empty: the onboard light is off
  std::vector<float> integral_;  // the integral at s = i * ds_
  double ds_ = 1.0;
};

/// Mean of equally weighted sub-frame radiances (motion blur across the exposure window).
cv::Mat averageFrames(const std::vector<cv::Mat>& radiances);

/// Exposes a radiance image (see ExposureSettings for the model). Noise for frame `frame_index`
/// comes from `rng` keyed by (frame, pixel): the same seed gives the same bits. The noise of each
/// pixel is a zero-mean, unit-variance Irwin-Hall(4) variate scaled to the shot + read std.
cv::Mat exposeImage(const cv::Mat& radiance, const ExposureSettings& exposure,
                    const RandomStream& rng, uint64_t frame_index);

}  // namespace rvio::sensors
