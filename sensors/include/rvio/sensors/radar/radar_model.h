// Ray-cast FMCW radar: world truth -> RadarScan (SPEC §3, issue 4).
//
// One frame, evaluated at mid-chirp (t_start + chirp/2):
//  1. rays on a grid in sine space, `rays_per_bin` per angle-FFT bin and axis, inside the FoV;
//  2. per hit: range r, bearing μ_R (the ray), v_r = −μᵀ(v_R − v_target_R) with
//     v_R = R_RB (v_B + ω_B × p_BR_B), and
//        SNR = snr_at_1m · ρ · cos(incidence) · G(az, el) / r⁴ / rays_per_bin²
//     (G: Gaussian two-way beam, gain_at_fov_edge_db at the edge of each axis);
//  3. range cut at min/max and binned (Δr); Doppler wrapped at ±v_max and binned (Δv);
//  4. per range–Doppler cell, returns closer than the angular resolution (|Δaz| < az_res and
//     |Δel| < el_res, greedy from the strongest) merge into one target: SNRs add, the bearing is
//     the SNR-weighted mean;
//  5. peak grouping (option, on by default): a target is dropped when a target of a neighbouring
//     range or Doppler bin (±1 each) within the angular resolution has a higher SNR;
//  6. per target: SNR fluctuation (log-normal), threshold; bearing noise in sine space,
//     σ = bearing_noise_scale · sin(resolution) / √(2 SNR), then snapped to the angle-FFT grid
//     (bins centred on multiples of 2/angle_fft_bins); targets outside the FoV after that dropped;
//  7. optional false alarms (Poisson) and specular single-bounce multipath ghosts;
//  8. the `max_points` strongest are kept, sorted by decreasing SNR.
// Reported point: p_R = r_bin · μ_grid, v_r = Doppler bin, snr_db. Fog and light play no part.
// Noise is drawn from RandomStream(seed, name + ".*") indexed by the scan index: same seed and
// inputs give the same bits.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "rvio/core/messages.h"
#include "rvio/sensors/radar/radar_params.h"
#include "rvio/core/random.h"
#include "rvio/sensors/ray_caster.h"

namespace rvio::sensors {

/// Rigid-body state of the body B carrying the radar, at mid-chirp.
struct BodyMotion {
  Eigen::Quaterniond q_IB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_IB_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_IB_I = Eigen::Vector3d::Zero();  ///< linear velocity of B's origin, world frame
  Eigen::Vector3d w_IB_B = Eigen::Vector3d::Zero();  ///< angular velocity, body frame
};

/// What happened inside one scan (for benchmarks and tests).
struct RadarScanStats {
  int rays = 0;          ///< rays cast
  int returns = 0;       ///< hits inside [min_range, max_range] with SNR > 0
  int targets = 0;       ///< after merging within range–Doppler cells
  int peaks = 0;         ///< after peak grouping
  int detections = 0;    ///< above threshold and inside the FoV after bearing noise
  int false_alarms = 0;
  int ghosts = 0;        ///< ghost returns (before merging)
  int dropped_by_cap = 0;
};

class RadarModel {
 public:
  /// Throws std::invalid_argument if `params` fail RadarParams::validate().
  RadarModel(const RadarParams& params, const SensorExtrinsics& T_BR, uint64_t seed,
             const std::string& name = "radar0");

  /// Simulates frame `scan_index`, which starts at `frame_start_ns`. `motion` and `world` must be
  /// the state at mid-chirp (frame_start_ns + chirp/2).
  RadarScan scan(TimeNs frame_start_ns, uint64_t scan_index, const BodyMotion& motion,
                 const RayCaster& world, RadarScanStats* stats = nullptr) const;

  const RadarParams& params() const { return params_; }
  const SensorExtrinsics& extrinsics() const { return T_BR_; }
  /// The ray directions in R (unit vectors, fixed for the model's lifetime).
  const std::vector<Eigen::Vector3d>& rayDirections_R() const { return rays_R_; }
  /// Width of one angle-FFT bin in sine space, 2 / angle_fft_bins.
  double sineBin() const { return 2.0 / params_.angle_fft_bins; }
  /// True if the bearing lies inside the field of view.
  bool inFieldOfView(const Eigen::Vector3d& mu_R) const;

 private:
  struct Return;
  struct Target;

  void collectReturns(const Eigen::Vector3d& origin_I, const Eigen::Matrix3d& R_IR,
                      const Eigen::Vector3d& v_R, const RayCaster& world,
                      std::vector<Return>& out, RadarScanStats& stats) const;
  bool makeReturn(double range, const Eigen::Vector3d& mu_R, double v_r, double snr_lin,
                  int ray, Return& out) const;
  void addTriangles(const Eigen::Vector3d& origin_I,
                    const Eigen::Matrix3d& R_RI,
                    const Eigen::Vector3d& v_R,
                    const RayCaster& world,
                    size_t k,
                    const RayHit& h,
                    const RayHit& h2,
                    double v2,
                    std::vector<Return>& out,
                    RadarScanStats& stats) const;
  std::vector<Target> mergeCells(std::vector<Return>& returns) const;
  std::vector<Target> keepPeaks(const std::vector<Target>& targets) const;
  bool measure(const Target& target, uint64_t scan_index, uint32_t draw, RadarPoint& out) const;
  void addFalseAlarms(uint64_t scan_index, std::vector<RadarPoint>& points,
                      RadarScanStats& stats) const;
  double gain(double az, double el) const;  ///< linear two-way antenna gain

  RadarParams params_;
  SensorExtrinsics T_BR_;
  std::vector<Eigen::Vector3d> rays_R_;
  RandomStream noise_;
  RandomStream false_alarm_rng_;
  double half_az_, half_el_, res_az_, res_el_;
};

}  // namespace rvio::sensors
