// Parameters of the simulated FMCW radar. Defaults: the paper's chirp table for the TI
// IWR6843AOPEVM (harness-notes §2): λ ≈ 5 mm, v_max = λ/(4 T_c), Δv = λ/(2 N T_c), Δr = c/(2B),
// about 4 virtual elements per axis (29° resolution), reported on a zero-padded angle-FFT grid.
//
// YAML (every key optional; degrees and milliseconds say so in their names):
//   radar:
//     rate_hz: 10                 chirp_duration_ms: 18.4
//     max_range_m: 20.013         min_range_m: 0.1        range_resolution_m: 0.078
//     v_max_mps: 3.995            doppler_resolution_mps: 0.133
//     az_resolution_deg: 29       el_resolution_deg: 29
//     fov_az_deg: 120             fov_el_deg: 120         (full angles: ±60°)
//     angle_fft_bins: 64          rays_per_bin: 2
//     snr_at_1m_db: 55            snr_threshold_db: 12    gain_at_fov_edge_db: -6
//     snr_fluctuation_db: 1.0     bearing_noise_scale: 1.0
//     max_points: 100             false_alarms_per_scan: 0    peak_grouping: true
//     multipath_ghosts: false     ghost_loss_db: 10       multipath_triangles: false
//     doppler_noise_std_mps: 0.1414213562373095
// Docs: docs/simulation.md ("Radar").
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "rvio/config/yaml_config.h"

namespace rvio::sensors {

struct RadarParams {
  double rate_hz = 10.0;
  double chirp_duration_ms = 18.4;  ///< the frame's chirping period; Doppler refers to its middle

  double max_range_m = 20.013;  ///< returns farther than this are cut
  double min_range_m = 0.1;     ///< closer returns are lost in the transmit leakage
  double range_resolution_m = 0.078;
  double v_max_mps = 3.995;  ///< Nyquist limit: radial speeds wrap into [−v_max, v_max)
  double doppler_resolution_mps = 0.133;

  double az_resolution_deg = 29.0;  ///< separability of two targets, not the reporting grid
  double el_resolution_deg = 29.0;
  double fov_az_deg = 120.0;  ///< full angle, symmetric about boresight (x_R)
  double fov_el_deg = 120.0;
  int angle_fft_bins = 64;  ///< reporting grid per axis in sine space, across [−1, 1)
  int rays_per_bin = 2;     ///< rays per angle-FFT bin and axis (ray grid = bins × this)

  /// SNR of a reflectivity-1 surface at 1 m, normal incidence, on boresight, filling one angle
  /// bin. SNR = snr_at_1m · ρ · cos(incidence) · G(az, el) / r⁴ (r in m).
  double snr_at_1m_db = 55.0;
  double snr_threshold_db = 12.0;  ///< detection threshold (CFAR stand-in)
  /// Two-way antenna gain at the FoV edge relative to boresight; Gaussian beam per axis in between.
  double gain_at_fov_edge_db = -6.0;
  double snr_fluctuation_db = 1.0;   ///< std of a log-normal target fluctuation (0: none)
  double bearing_noise_scale = 1.0;  ///< σ_sine = scale · sin(resolution) / √(2 SNR); 0: none

  int max_points = 100;  ///< cap per frame (the strongest are kept)
  /// Keep only targets that are local SNR maxima over the neighbouring range and Doppler bins
  /// (TI's peak grouping): an extended surface gives a point per peak, not one per range bin.
  bool peak_grouping = true;
  double false_alarms_per_scan = 0.0;  ///< Poisson mean of noise detections per frame
  bool multipath_ghosts = false;       ///< specular single-bounce ghosts
  /// With multipath_ghosts: also the two triangle paths of each bounce (radar → A → B → radar and
  /// back the other way, B seen directly). Their radial speed averages both ends' rates, so it
  /// does not match the bearing they arrive along (the mirror ghost's does).
  bool multipath_triangles = false;
  double ghost_loss_db = 10.0;         ///< extra loss of a ghost path

  /// The sensor's stated per-point radial-speed error σ, m/s: what the harness gives the
  /// estimator as its Doppler noise (variance σ²). Not used to simulate: the model's error comes
  /// from the Doppler bins and the bearing noise above. For this model: bearings on a 64-bin sine
  /// grid with σ_sin = sin 29° / √(2 SNR) (0.03–0.09 at 12–20 dB) make a point's radial speed err
  /// by |v| σ_sin ≈ 0.1–0.3 m/s at 4 m/s, on top of the 0.133 m/s bins, so σ = √0.02 (0.14 m/s)
  /// rather than the 0.045 m/s (0.002 m²/s²) of the paper's real sensor, the estimator's default
  /// (docs/results/2026-12-15-doppler-noise.md).
  /// Empty: not stated (a recording whose radar.yaml lacks the key); the estimator's default.
  std::optional<double> doppler_noise_std_mps = 0.1414213562373095;  // √0.02: σ² == 0.02 exactly

  /// Reads the keys above from `reader`, reporting bad values and impossible combinations to its
  /// Diagnostics. The caller may read more keys (e.g. extrinsics) and then calls reader.finish().
  void read(config::MapReader& reader);
  /// Checks the relations between keys (also done by read()); throws std::invalid_argument
  /// naming the key when a value is impossible.
  void validate() const;
  /// Writes every key and its value into the current map of `out`.
  void write(YAML::Emitter& out) const;
  /// The same keys as YAML text (a flat map, indented by `indent` spaces), readable by read().
  std::string toYaml(int indent = 0) const;

  double chirpDurationNs() const { return chirp_duration_ms * 1e6; }
  double framePeriodNs() const { return 1e9 / rate_hz; }
};

}  // namespace rvio::sensors
