// Small datasets written with DatasetWriter for tests of the dataset reader and `radvio replay`.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <sstream>
#include <string>

#include "rvio/sim/stream/dataset.h"

namespace rvio::sim::test_support {

inline DatasetCalibration calibration() {
  DatasetCalibration c;
  PinholeIntrinsics k;
  k.width = 16;
  k.height = 12;
  k.fx = 8.25;
  k.fy = 8.5;
  k.cx = 7.5;
  k.cy = 5.5;
  c.camera = k;
  c.T_BC.q_BS = Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5);
  c.T_BC.p_BS_B = {0.1, 0.02, -0.03};
  sensors::RadarParams radar;
  radar.chirp_duration_ms = 20.0;
  c.radar = radar;
  c.T_BR.q_BS = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  c.T_BR.p_BS_B = {0.05, 0, 0.01};
  c.imu.gyroscope_noise_density = 1.25e-4;
  return c;
}

// 100 ms of IMU at 200 Hz, images at 0, 50 ms, radar frames with one empty scan.
inline void writeSmallDataset(const std::string& dir, std::vector<ImuSample>* imu_out = nullptr) {
  DatasetInfo info;
  info.name = "small";
  info.seed = 7;
  info.drift_variant = "return_to_start";
  info.length_m = 1.0 / 3.0;
  info.estimator.radar_rotation_prior_error_deg = {1.0 / 3, -80.0, 1e-3};
  info.faults.drop_probability = {0.0, 0.25, 1.0 / 3};
  info.faults.camera_blackout = FaultInterval{1.5, 2.0};
  DatasetWriter w(dir, info, calibration());
  for (int k = 0; k <= 20; ++k) {
    ImuSample s;
    s.t_ns = k * 5'000'000;
    s.acc_B = {0.1 / 3 + k, -9.81 * std::sqrt(2.0), 1e-17};
    s.gyr_B = {std::acos(-1.0) / 7, -1.0 / 3, 3e300};
    if (imu_out) imu_out->push_back(s);
    w.onImu(s);
    if (k % 10 == 0) {
      Image img;
      img.t_ns = s.t_ns;
      img.gray = cv::Mat(12, 16, CV_8UC1);
      for (size_t i = 0; i < img.gray.total(); ++i) img.gray.data[i] = static_cast<uint8_t>(i * 7 + k);
      w.onImage(img);
    }
    if (k % 4 == 2) {  // mid-chirp on this IMU stamp: frame start 10 ms earlier
      RadarScan scan;
      scan.t_ns = s.t_ns - 10'000'000;
      scan.chirp_duration_ns = 20'000'000;
      if (k != 6) {
        for (int p = 0; p < 3; ++p) {
          RadarPoint pt;
          pt.p_R = {1.0 / (p + 3), p * 0.1, -0.2};
          pt.v_r = -std::sqrt(p + 2.0);
          pt.snr_db = 20.0 / 3;
          scan.points.push_back(pt);
        }
      }
      w.onRadar(scan);
    }
    GroundTruthState g;
    g.t_ns = s.t_ns;
    g.p_IB_I = {k * 0.01, 1.0 / 3, 2};
    g.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(k * 0.01, Eigen::Vector3d::UnitZ()));
    g.v_I = {2, 0, 0};
    g.b_a = {1e-3, 0, 0};
    w.addGroundTruth(g);
  }
  w.finish();
  EXPECT_GT(w.bytesWritten(), 1000u);
}

// A quadrotor at rest for `seconds`: IMU at 200 Hz reading gravity, 20 Hz images, 10 Hz radar
// scans of one static point, ground truth at the origin.
inline void writeRestingDataset(const std::string& dir, double seconds) {
  DatasetInfo info;
  info.name = "resting";
  info.duration_s = seconds;
  DatasetWriter w(dir, info, calibration());
  for (int k = 0; k * 5e-3 <= seconds + 1e-9; ++k) {
    ImuSample s;
    s.t_ns = k * 5'000'000LL;
    s.acc_B = {0.0, 0.0, 9.81};
    w.onImu(s);
    if (k % 10 == 0) {
      Image img;
      img.t_ns = s.t_ns;
      img.gray = cv::Mat(12, 16, CV_8UC1, cv::Scalar(k % 256));
      w.onImage(img);
    }
    if (k % 20 == 2) {
      RadarScan scan;
      scan.t_ns = s.t_ns - 10'000'000;
      scan.chirp_duration_ns = 20'000'000;
      RadarPoint p;
      p.p_R = {3, 0, 0};
      p.snr_db = 30;
      scan.points.push_back(p);
      w.onRadar(scan);
    }
    GroundTruthState g;
    g.t_ns = s.t_ns;
    g.p_IB_I = {k * 1e-4, 0, 0};  // creeps 2 cm/s so that the path has a length
    w.addGroundTruth(g);
  }
  w.finish();
}

/// Rewrites `file` without its lines that contain `text` (e.g. to drop a calibration key).
inline void removeLinesContaining(const std::string& file, const std::string& text) {
  std::ifstream in(file);
  std::istringstream lines(std::string((std::istreambuf_iterator<char>(in)), {}));
  std::string out;
  for (std::string l; std::getline(lines, l);) {
    if (l.find(text) == std::string::npos) out += l + "\n";
  }
  in.close();
  std::ofstream(file) << out;
}

}  // namespace rvio::sim::test_support
