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
// returns of one range–Doppler cell merge. Fusing those scans walks the rotation off.
// Docs: docs/estimator.md ("Radar fusion"); measured in
// docs/results/2026-12-15-excitation-gate.md.
//
// Measure: σ₂ = √λ₂, λ₂ the second largest eigenvalue of the covariance of the scan's unit
// bearings (the points the Doppler pre-filter accepts; sine units ≈ radians, 0 below 3 points).
// The extrinsics are held unless the MEDIAN σ₂ over the last `window_scans` scans reaches
// min_bearing_spread: a single wide scan (a few scattered ground points) does not open the gate.
// Over grass σ₂ stays below 0.15 most of the time; in the forest and indoors it stays above.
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
