// Filter consistency: the NEES (normalised estimation error squared) of position, attitude and
// velocity from the estimator's own covariance, per run and averaged over a campaign's runs.
//
// <config>_covariance.csv (run folder, at most 10 Hz, at stamps of <config>.tum):
//   t,vx,vy,vz, pos_xx,pos_xy,pos_xz,pos_yy,pos_yz,pos_zz, att_xx..att_zz, vel_xx..vel_zz
//   the estimated body velocity v_B [m/s] and the upper triangles of the 3×3 covariance blocks
//   of the estimator's error state (rvio/estimator/state/state_layout.h):
//     δp_IB_I [m²] (world frame), δθ_IB [rad²] (q_true = q_est ⊗ Exp(δθ), body side),
//     δv_B [(m/s)²] (body frame).
// <config>_nees.csv: t,nees_pos,nees_att,nees_vel, each ~ χ²(3) for a consistent filter.
// A value that is not finite (a block not positive definite, a diverged estimate) is an empty
// cell in both files, and reads back as NaN.
//
// The errors, in that convention, after aligning the estimate's frame to the ground truth's at
// the first estimate pose by a translation and a rotation about z (the filter's gauge: its
// initial position and heading are fixed, its tilt is estimated from gravity and stays in the
// error): δp = p_true − p_est, δθ = Log(q_est⁻¹ ⊗ q_true), δv = R_IB,trueᵀ v_I,true − v_B,est
// with v_I,true the central difference of the ground-truth positions over ±5 ms. NEES = δᵀP⁻¹δ.
//
// Over N runs the average NEES of a k-dimensional error is consistent when it lies inside the
// two-sided 95 % band [χ²(0.025; N·k)/N, χ²(0.975; N·k)/N].
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rvio/eval/trajectory.h"

namespace rvio::eval {

struct CovarianceRecord {
  TimeNs t_ns = 0;
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();
  Eigen::Matrix3d P_pos = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d P_att = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d P_vel = Eigen::Matrix3d::Zero();
};

struct NeesRecord {
  TimeNs t_ns = 0;
  double pos = 0.0, att = 0.0, vel = 0.0;  ///< NaN where a block is not positive definite
};

void writeCovarianceCsv(const std::string& path, const std::vector<CovarianceRecord>& rows);
/// Throws std::runtime_error naming the file and line of a malformed row.
std::vector<CovarianceRecord> readCovarianceCsv(const std::string& path);

/// The NEES at every covariance record whose stamp is in `estimate` and inside the ground truth
/// (others are skipped). `estimate` must have increasing stamps.
std::vector<NeesRecord> computeNees(const Trajectory& ground_truth,
                                    const Trajectory& estimate,
                                    const std::vector<CovarianceRecord>& covariance);

void writeNeesCsv(const std::string& path, const std::vector<NeesRecord>& rows);
/// Throws std::runtime_error naming the file and line of a malformed row.
std::vector<NeesRecord> readNeesCsv(const std::string& path);

/// The average NEES over runs in one time bin, with the 95 % band for that many runs.
struct AverageNees {
  double t_s = 0.0;  ///< the bin's start, seconds after the runs' first record
  int runs = 0;      ///< N: runs with a finite value in the bin
  double pos = 0.0, att = 0.0, vel = 0.0;
  double lower = 0.0, upper = 0.0;  ///< χ²(0.025; 3N)/N, χ²(0.975; 3N)/N
};

/// Each run's records binned by time since its first record (bin_s wide; a run's first record
/// in a bin counts), then averaged over the runs; bins without a run are left out.
std::vector<AverageNees> averageNees(const std::vector<std::vector<NeesRecord>>& runs,
                                     double bin_s = 0.5);

}  // namespace rvio::eval
