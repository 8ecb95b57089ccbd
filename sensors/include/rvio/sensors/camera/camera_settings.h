// Settings of the simulated camera (SPEC §3: Blackfly S class, 720x540 mono, 20 Hz, ~90° FoV):
// geometry, exposure and noise, lighting of the scene, fog and motion blur. Each value has a
// physical meaning; CameraSettings::read() validates a scenario's `camera:` section.
#pragma once

#include <optional>
#include <string>

#include "rvio/config/yaml_config.h"
#include "rvio/core/messages.h"

namespace rvio::sensors {

/// Auto-exposure and gain, as machine-vision cameras run it (the Blackfly S's ExposureAuto and
/// GainAuto): after each frame the controller moves the frame's mean level (DN above black, over
/// the range 255 - black) towards `target` by at most `max_step_stops` per frame, short of
/// clipping the brightest 1 % of the pixels. It lengthens the exposure first, up to
/// `max_exposure_ms`, then raises the gain, up to `max_gain_db`; darkening, it lowers the gain
/// first. The next frame uses the new values (one frame of latency).
struct AutoExposureSettings {
  bool enabled = false;
  double target = 0.35;          ///< mean level aimed at, in (0, 1)
  double max_exposure_ms = 20.0;  ///< <= the frame period (1000 / rate_hz)
  double max_gain_db = 24.0;     ///< >= 0
  double max_step_stops = 1.0;   ///< largest change of exposure x gain per frame, in stops (x2)
  static constexpr double kMinExposureMs = 0.02;
  /// No change while the level is within this fraction of the target (no flicker from noise).
  static constexpr double kDeadband = 0.05;
};

/// Exposure and sensor noise. A rendered value r in [0, 1] is the irradiance relative to the one
/// that fills the pixel well in the reference exposure (kReferenceExposureMs at 0 dB):
///   N_e  = r * full_well_e * exposure_ms / kReferenceExposureMs           (signal electrons)
///   DN   = black_level_dn + g * (255 / full_well_e) * (min(N_e, full_well_e) + n),  g = 10^(gain_db/20)
///   n    ~ Normal(0, N_e + read_noise_e²)                                 (shot + read noise)
/// then rounded and clamped to [0, 255].
struct ExposureSettings {
  static constexpr double kReferenceExposureMs = 5.0;
  double exposure_ms = 5.0;
  double gain_db = 0.0;
  double full_well_e = 10000.0;
  double read_noise_e = 5.0;
  double black_level_dn = 2.0;
  bool noise = true;  ///< false: the noiseless mean image (for tests and figures)
  /// With auto.enabled, exposure_ms and gain_db are the first frame's values (clamped to the
  /// controller's limits).
  AutoExposureSettings auto_exposure;

  /// Electrons per unit rendered value.
  double electronsPerUnit() const { return full_well_e * exposure_ms / kReferenceExposureMs; }
  /// Digital numbers per electron.
  double dnPerElectron() const;
  /// Standard deviation (DN) of a pixel whose rendered value is r, before rounding.
  double noiseStdDn(double r) const;
};

/// A spotlight on the quadrotor looking along the camera axis; it lights only what is near:
/// intensity falls with distance d by 1 / (a0 + a2 d²), a0 = 0.25, close to the inverse-square
/// law, and with the angle ψ off its axis by cos(ψ)^exponent inside the cone ψ <= cutoff.
struct OnboardLightSettings {
  static constexpr double kAttenuationConstant = 0.25;  ///< a0 of GL's 1 / (a0 + a1 d + a2 d²)
  bool enabled = false;
  double cutoff_deg = 30.0;        ///< half-angle of the cone
  double exponent = 8.0;           ///< falloff inside the cone
  double intensity = 1.0;          ///< diffuse level
  double attenuation_quadratic = 1.0;  ///< a2, 1/m²
};

/// Scene lighting applied at run time. Darkness = ambient 0, headlight 0, scene lights off, sky 0.
struct LightingSettings {
  double ambient = 0.1;           ///< non-directional light level (MuJoCo headlight ambient)
  double headlight = 0.4;         ///< diffuse light from the viewpoint (MuJoCo headlight diffuse)
  bool scene_lights = true;       ///< the scene's lights "scene_light_<k>"
  double scene_light_scale = 1.0;  ///< multiplies their intensity
  /// Brightness of the open sky (pixels where nothing was hit) as a rendered value in [0, 1];
  /// 0 in the dark. Painted after rendering: MuJoCo's skybox costs ~10 ms a frame at 720x540.
  double sky = 0.8;
  OnboardLightSettings onboard;
};

/// Fog. Koschmieder's law on the range d of each pixel: I = J e^{-βd} + L_inf (1 - e^{-βd}),
/// β = 3.912 / visibility (contrast falls to 2 % at the visibility distance), plus the onboard
/// light's single-scattering glow (camera_image_model.h: FogScattering). L_inf, the radiance of
/// a fog of infinite depth, follows the light that reaches the fog; `airlight` replaces the whole
/// in-scattered light by a constant A (L_inf = A, no glow).
struct FogSettings {
  enum class Model { kDepth, kGl };  ///< depth buffer post-process, or GL's exponential fog
  double visibility_m = 0.0;  ///< 0: no fog
  Model model = Model::kDepth;
  /// A, the fog's own brightness as a rendered value in [0, 1]; unset (`auto`, the default): from
  /// the illumination.
  std::optional<double> airlight;

  bool enabled() const { return visibility_m > 0.0; }
  double beta() const { return 3.912 / visibility_m; }
};

struct CameraSettings {
  int width = 720;
  int height = 540;
  double fov_deg = 90.0;  ///< horizontal field of view
  double rate_hz = 20.0;
  int blur_subframes = 1;  ///< renders averaged across the exposure (1: no motion blur)
  bool shadows = false;
  double near_m = 0.05, far_m = 200.0;  ///< clipping distances of the renderer
  /// Camera origin in the body frame, and the downward tilt of the optical axis from body +x.
  Eigen::Vector3d p_BC_B = Eigen::Vector3d(0.1, 0.0, 0.0);
  double pitch_down_deg = 0.0;
  ExposureSettings exposure;
  LightingSettings lighting;
  FogSettings fog;

  /// Reads the keys of a `camera:` map over the defaults, reporting every problem to the
  /// reader's diagnostics (zero resolution, FoV outside (0, 180), negative visibility, ...).
  /// Calls r.finish(): unknown keys are reported too.
  static CameraSettings read(config::MapReader& r);

  /// Writes every key read() reads (the effective settings), inside an open YAML map.
  void write(YAML::Emitter& out) const;

  /// Camera -> body: a forward camera (z_C = x_B, x_C = -y_B, y_C = -z_B) pitched down.
  SensorExtrinsics extrinsics() const;

  /// Square-pixel pinhole with the principal point at the image centre, OpenCV convention:
  /// fx = fy = (W / 2) / tan(fov / 2), cx = (W - 1) / 2, cy = (H - 1) / 2.
  PinholeIntrinsics intrinsics() const;
  /// Vertical field of view in degrees (what MuJoCo's camera fovy wants).
  double fovyDeg() const;
  /// Period between frames.
  TimeNs periodNs() const;
};

}  // namespace rvio::sensors
