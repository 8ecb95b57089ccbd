// Stamped body poses and the TUM trajectory format.
//
// TUM: one pose per line, "t tx ty tz qx qy qz qw" (seconds with 9 decimals, position of B in I,
// Hamilton quaternion q_IB scalar-last), '#' starts a comment line.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "rvio/core/time.h"

namespace rvio::eval {

struct StampedPose {
  TimeNs t_ns = 0;
  Eigen::Vector3d p_IB_I = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_IB = Eigen::Quaterniond::Identity();
};

using Trajectory = std::vector<StampedPose>;

/// Writes a TUM file; throws std::runtime_error naming the path if it cannot be written.
void writeTum(const std::string& path, const Trajectory& trajectory);

/// Whether readTum accepts nan/inf in a pose (an estimate that blew up is a result to classify as
/// failed, not a malformed file). Stamps must always be finite.
enum class NonFiniteValues { kReject, kAccept };

/// Reads a TUM file; throws std::runtime_error naming the path and line on a malformed row,
/// a non-finite value (unless accepted), a non-unit quaternion, a stamp outside the int64
/// nanosecond range or non-increasing stamps. The file is read bounded (rvio/core/file_read.h:
/// a regular file of at most kTrajectoryFile's size).
Trajectory readTum(const std::string& path, NonFiniteValues non_finite = NonFiniteValues::kReject);
/// The same for the text of a TUM file; `source` names it in messages.
Trajectory parseTum(const std::string& text, const std::string& source,
                    NonFiniteValues non_finite = NonFiniteValues::kReject);

}  // namespace rvio::eval
