// Continuous-time process-noise densities (PSD, unit²/s) driving the error state. One entry per
// error-state block (state_layout.h); the discrete covariance of a step of dt is PSD·dt.
#pragma once

namespace rvio::estimator {

struct ProcessNoise {
  double pos = 1e-4;           ///< m²/s, position random walk
  double vel = 1.9e-6;         ///< m²/s³, accelerometer white noise
  double att = 3e-9;           ///< rad²/s, gyro white noise (also drives velocity and features)
  double acc_bias = 7.3e-9;    ///< (m/s²)²/s
  double gyr_bias = 2.8e-12;   ///< (rad/s)²/s
  double cam_pos = 1e-8;       ///< m²/s (only when camera extrinsics are estimated)
  double cam_att = 1e-8;       ///< rad²/s
  double radar_pos = 1e-8;     ///< m²/s (only when the radar block exists)
  double radar_att = 1e-8;     ///< rad²/s
  double bearing = 1e-5;       ///< rad²/s per tangent axis
  double inv_distance = 1e-4;  ///< (1/m)²/s

  /// ROVIO's defaults (rovio.info).
  static ProcessNoise rovio() {
    ProcessNoise n;
    n.pos = 1e-4;
    n.vel = 4e-6;
    n.att = 7.6e-7;
    n.acc_bias = 1e-8;
    n.gyr_bias = 3.8e-7;
    return n;
  }
  /// RadVIO's VectorNav VN100 values from the Allan variance (the defaults above).
  static ProcessNoise vn100() { return ProcessNoise(); }
};

}  // namespace rvio::estimator
