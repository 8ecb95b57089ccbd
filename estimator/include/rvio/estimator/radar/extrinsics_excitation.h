// Excitation gate of the radar extrinsics (our addition; min_bearing_spread 0 is the paper):
// whether the Doppler updates of a scan may move the radar lever arm and rotation, or hold them
// (doppler_update.h, hold_extrinsics).
//
// Why: a radar that sees only the ground ahead (an open field: bearings within ~10° of one
// direction) measures essentially one velocity component. The rotation is then observable only
// through the small bearing spread, where any bearing-correlated error looks exactly like a
// rotation, δh = (μ × v_R)ᵀ δθ being linear in μ. Such errors are physical: the angle estimate
// is noisy (σ ≈ resolution / √(2 SNR)), so given the reported bearing the true one lies towards
// the middle of the ground's narrow bearing distribution (errors in variables), and unresolved
// returns of one range–Doppler cell merge. Fusing those scans walks the rotation 10–22° off in
// 30 s over grass.
//
// Measured on replays of 14 field crops (field1's path at 2–12 m/s and at ground reflectivity
// 0.3–0.01, field1_short, field2_short; radvio, the harness's bearing noise, doppler_update.h):
// radvio lost in 3 with the gate off, in none with it on; forest1–4 and indoor_dark1 unchanged
// within run-to-run spread (forest mean APE 0.239 → 0.242 m, RPE 0.072 → 0.079 m), and the 80°
// rotation prior still converges (forest1: 1.25° at 10 s, 0.41° final). A threshold of 0.2 held
// 10–40 % of the scans of test/support's synthetic radar-inertial world (σ₂ 0.15–0.2), where
// holding a rotation still 80° off stopped 3 of 8 seeds from converging: 0.15 holds none there.
//
// Measure: σ₂ = √λ₂, λ₂ the second largest eigenvalue of the covariance of the scan's unit
// bearings (the points the Doppler pre-filter accepts; sine units ≈ radians, 0 below 3 points).
// The extrinsics are held unless the MEDIAN σ₂ over the last `window_scans` scans reaches
// min_bearing_spread: a single wide scan (a few scattered ground points) does not open the gate.
// Per-scan σ₂ measured on recordings (10th / 50th / 90th percentile): forest 0.21 / 0.26 / 0.32,
// indoors 0.32 / 0.36 / 0.40, field over grass 0.00–0.06 / 0.03–0.09 / 0.14–0.18.
#pragma once

#include <deque>

#include "rvio/estimator/radar/doppler_model.h"
#include "rvio/core/messages.h"

namespace rvio::estimator::radar {

struct ExtrinsicsExcitationConfig {
  double min_bearing_spread = 0.15;  ///< median σ₂ that lets a scan update the extrinsics
  int window_scans = 10;             ///< scans in the median (1 s of a 10 Hz radar)
};

/// σ₂ of the header for the points of `scan` that `filter` accepts.
double bearingSpread(const RadarScan& scan, const RadarPointFilter& filter);

class ExtrinsicsExcitationGate {
 public:
  explicit ExtrinsicsExcitationGate(ExtrinsicsExcitationConfig config = {}) : config_(config) {}

  /// Adds the scan's σ₂ to the window; true when the extrinsics are to be held for this scan.
  bool holdExtrinsics(const RadarScan& scan, const RadarPointFilter& filter);
  /// The median σ₂ of the window (0 when empty).
  double medianSpread() const;

 private:
  ExtrinsicsExcitationConfig config_;
  std::deque<double> spreads_;
};

}  // namespace rvio::estimator::radar
