// The timestamped messages through which the harness (or a recording, or a real robot) talks to
// the estimator. Nothing here knows where the data came from.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "rvio/core/time.h"

namespace rvio {

/// One IMU sample in the body frame B (= IMU frame).
struct ImuSample {
  TimeNs t_ns = 0;
  Eigen::Vector3d acc_B = Eigen::Vector3d::Zero();  ///< specific force f = R_IB^T (a_I - g_I), m/s²
  Eigen::Vector3d gyr_B = Eigen::Vector3d::Zero();  ///< angular rate of B w.r.t. I, in B, rad/s
};

/// One grayscale camera image, stamped at mid-exposure.
struct Image {
  TimeNs t_ns = 0;
  cv::Mat gray;  ///< CV_8UC1, row-major, top row first
  double exposure_ms = 0.0;  ///< the camera's exposure and gain of this frame (0: not known)
  double gain_db = 0.0;
};

/// One radar detection in the radar frame R.
struct RadarPoint {
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();  ///< position of the target, m
  double v_r = 0.0;     ///< measured radial speed, m/s; v_r = -mu^T v_R (negative when approaching)
  double snr_db = 0.0;  ///< signal-to-noise ratio, dB
};

/// One radar frame. Stamped at frame start; the Doppler refers to the middle of the chirp.
struct RadarScan {
  TimeNs t_ns = 0;               ///< frame start
  TimeNs chirp_duration_ns = 0;  ///< duration of the chirp (frame), e.g. 18.4 ms
  std::vector<RadarPoint> points;

  /// The time the radial speeds refer to.
  TimeNs midChirpNs() const { return t_ns + chirp_duration_ns / 2; }
};

/// Pinhole intrinsics of a camera with `width` x `height` pixels. Pixel coordinates follow OpenCV:
/// the centre of the top-left pixel is (0, 0), u grows right, v grows down; u = fx x/z + cx.
struct PinholeIntrinsics {
  int width = 720;
  int height = 540;
  double fx = 360.0, fy = 360.0;  ///< focal lengths, px
  double cx = 359.5, cy = 269.5;  ///< principal point, px
};

/// Rigid transform of a sensor S relative to the body B: p_B = q_BS * p_S + p_BS_B.
struct SensorExtrinsics {
  Eigen::Quaterniond q_BS = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_BS_B = Eigen::Vector3d::Zero();
};

}  // namespace rvio
