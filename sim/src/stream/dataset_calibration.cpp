// Kalibr-style calibration files of a dataset and dataset.yaml, read through rvio::config (every
// problem with file:line:col and key).
#include <cmath>
#include <sstream>

#include "dataset_csv.h"
#include "png_format.h"
#include "rvio/config/yaml_config.h"
#include "rvio/sensors/radar/radar_io.h"

namespace rvio::sim::dataset {
namespace {

void throwIfAny(const config::Diagnostics& diag) {
  if (!diag.ok()) throw DatasetError(config::ConfigError(diag.issues()).what());
}

// T_cam_imu: four rows of four numbers, a rigid transform with last row 0 0 0 1.
bool readTransform(config::MapReader& r, const std::string& key, SensorExtrinsics& T_BS_out) {
  const YAML::Node n = r.raw(key);
  if (!n.IsDefined()) {
    r.fail(key, "is required (a 4x4 matrix, rows of [r r r t])");
    return false;
  }
  Eigen::Matrix4d T;
  bool ok = n.IsSequence() && n.size() == 4;
  for (int i = 0; ok && i < 4; ++i) {
    ok = n[i].IsSequence() && n[i].size() == 4;
    for (int j = 0; ok && j < 4; ++j) {
      try {
        T(i, j) = n[i][j].as<double>();
        ok = std::isfinite(T(i, j));
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
  }
  const Eigen::Matrix3d R = ok ? Eigen::Matrix3d(T.topLeftCorner<3, 3>()) : Eigen::Matrix3d();
  if (ok) {
    ok = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0 &&
         (T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() < 1e-12;
  }
  if (!ok) {
    r.fail(key, "expected a 4x4 rigid transform (rotation rows, last row [0, 0, 0, 1])");
    return false;
  }
  // T is T_SB (p_S = T p_B); the extrinsics are its inverse.
  T_BS_out.q_BS = Eigen::Quaterniond(R.transpose()).normalized();
  T_BS_out.p_BS_B = -R.transpose() * T.topRightCorner<3, 1>();
  return true;
}

std::string matrixRows(const Eigen::Matrix4d& T, const char* indent) {
  std::ostringstream o;
  for (int i = 0; i < 4; ++i) {
    o << indent << "- [";
    for (int j = 0; j < 4; ++j) o << (j ? ", " : "") << exact(T(i, j));
    o << "]\n";
  }
  return o.str();
}

}  // namespace

std::string camchainYaml(const PinholeIntrinsics& k, const SensorExtrinsics& T_BC) {
  Eigen::Matrix4d T_CB = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d R_CB = T_BC.q_BS.toRotationMatrix().transpose();
  T_CB.topLeftCorner<3, 3>() = R_CB;
  T_CB.topRightCorner<3, 1>() = -R_CB * T_BC.p_BS_B;
  std::ostringstream o;
  o << "# Kalibr camchain: pinhole camera, no distortion. T_cam_imu maps body (IMU) points into the\n"
       "# camera frame (x right, y down, z forward): p_C = T_cam_imu p_B.\n"
    << "cam0:\n"
    << "  camera_model: pinhole\n"
    << "  intrinsics: [" << exact(k.fx) << ", " << exact(k.fy) << ", " << exact(k.cx) << ", "
    << exact(k.cy) << "]\n"
    << "  distortion_model: radtan\n"
    << "  distortion_coeffs: [0, 0, 0, 0]\n"
    << "  resolution: [" << k.width << ", " << k.height << "]\n"
    << "  T_cam_imu:\n"
    << matrixRows(T_CB, "  ")
    << "  timeshift_cam_imu: 0.0\n"
    << "  rostopic: /cam0/image_raw\n";
  return o.str();
}

std::string imuYaml(const ImuCalibration& imu) {
  std::ostringstream o;
  o << "# Kalibr IMU noise model (continuous time); the IMU frame is the body frame B.\n"
    << "imu0:\n"
    << "  T_i_b:\n"
    << matrixRows(Eigen::Matrix4d::Identity(), "  ")
    << "  accelerometer_noise_density: " << exact(imu.accelerometer_noise_density) << "\n"
    << "  accelerometer_random_walk: " << exact(imu.accelerometer_random_walk) << "\n"
    << "  gyroscope_noise_density: " << exact(imu.gyroscope_noise_density) << "\n"
    << "  gyroscope_random_walk: " << exact(imu.gyroscope_random_walk) << "\n"
    << "  update_rate: " << exact(imu.rate_hz) << "\n"
    << "  rostopic: /imu0\n";
  return o.str();
}

namespace {
/// "# comment" and `key:` with the map `write` emits (YAML::Emitter writes doubles exactly).
template <class Write>
void appendSection(std::ostringstream& o, const char* key, const char* comment, Write&& write) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << key << YAML::Value << YAML::BeginMap;
  write(e);
  e << YAML::EndMap << YAML::EndMap;
  o << "# " << comment << "\n" << e.c_str() << "\n";
}
}  // namespace

std::string infoYaml(const DatasetInfo& info) {
  std::ostringstream o;
  o << "# Recorded by radvio record.\n"
    << "name: " << info.name << "\n"
    << "seed: " << info.seed << "\n"
    << "drift_variant: " << info.drift_variant << "\n";
  if (info.length_m) o << "length_m: " << exact(*info.length_m) << "\n";
  if (info.duration_s) o << "duration_s: " << exact(*info.duration_s) << "\n";
  // the scenario's sections, written by the scenario file's own writers
  appendSection(o, "estimator",
                "the estimators' radar rotation prior: the mount in radar0/radar.yaml rotated by "
                "radar_rotation_prior_error_deg (radar frame, degrees), as in the live run",
                [&](YAML::Emitter& e) { writeEstimatorSettings(e, info.estimator); });
  if (info.faults.any()) {
    appendSection(o, "faults",
                  "the recorded scenario's faults, applied to this undamaged stream by radvio "
                  "replay",
                  [&](YAML::Emitter& e) { writeFaultSettings(e, info.faults); });
  }
  return o.str();
}

namespace {

void camchainFrom(const YAML::Node& root,
                  config::Diagnostics& diag,
                  PinholeIntrinsics& k,
                  SensorExtrinsics& T_BC) {
  throwIfAny(diag);  // the file itself: missing, not a file, not YAML
  config::MapReader top(root, "", diag);
  config::MapReader cam = top.map("cam0", true);
  std::string model;
  cam.required("camera_model", model, config::oneOf({"pinhole"}));
  std::vector<double> intrinsics, distortion, resolution;
  if (cam.required("intrinsics", intrinsics) &&
      (intrinsics.size() != 4 || !(intrinsics[0] > 0) || !(intrinsics[1] > 0))) {
    cam.fail("intrinsics", "expected [fu, fv, pu, pv] with focal lengths fu, fv > 0");
  }
  cam.optional("distortion_model", model, config::oneOf({"radtan", "none"}));
  if (cam.optional("distortion_coeffs", distortion)) {
    for (double d : distortion) {
      if (d != 0.0) cam.fail("distortion_coeffs", "must be zero (undistorted images only)");
    }
  }
  // range first: a double outside int's range cannot be converted (undefined behaviour)
  const auto whole_pixels = [](double x) {
    return x >= 1 && x <= kMaxImageSide && x == std::floor(x);
  };
  if (cam.required("resolution", resolution) &&
      (resolution.size() != 2 || !whole_pixels(resolution[0]) || !whole_pixels(resolution[1]))) {
    cam.fail("resolution",
             "expected [width, height] in whole pixels, each in [1, " +
                 std::to_string(kMaxImageSide) + "]");
  }
  readTransform(cam, "T_cam_imu", T_BC);
  double timeshift = 0.0;
  cam.optional("timeshift_cam_imu", timeshift);
  if (timeshift != 0.0) cam.fail("timeshift_cam_imu", "must be 0 (stamps are mid-exposure)");
  std::string topic;
  cam.optional("rostopic", topic);
  cam.optional("cam_overlaps", distortion);
  cam.finish();
  top.finish();
  throwIfAny(diag);
  k.fx = intrinsics[0];
  k.fy = intrinsics[1];
  k.cx = intrinsics[2];
  k.cy = intrinsics[3];
  k.width = static_cast<int>(resolution[0]);
  k.height = static_cast<int>(resolution[1]);
}

void imuYamlFrom(const YAML::Node& root, config::Diagnostics& diag, ImuCalibration& imu) {
  throwIfAny(diag);  // the file itself: missing, not a file, not YAML
  config::MapReader top(root, "", diag);
  config::MapReader r = top.map("imu0", true);
  r.required("accelerometer_noise_density", imu.accelerometer_noise_density, config::positive());
  r.required("accelerometer_random_walk", imu.accelerometer_random_walk, config::nonNegative());
  r.required("gyroscope_noise_density", imu.gyroscope_noise_density, config::positive());
  r.required("gyroscope_random_walk", imu.gyroscope_random_walk, config::nonNegative());
  r.required("update_rate", imu.rate_hz, config::positive());
  SensorExtrinsics T_ib;
  if (r.has("T_i_b")) readTransform(r, "T_i_b", T_ib);
  std::string topic;
  r.optional("rostopic", topic);
  r.finish();
  top.finish();
  throwIfAny(diag);
}

void radarYamlFrom(const YAML::Node& root,
                   config::Diagnostics& diag,
                   sensors::RadarParams& params,
                   SensorExtrinsics& T_BR) {
  throwIfAny(diag);  // the file itself: missing, not a file, not YAML
  config::MapReader top(root, "", diag);
  std::string name;
  top.optional("name", name);
  config::MapReader ext = top.map("extrinsics", true);
  std::vector<double> q;
  if (ext.required("q_BR_xyzw", q) &&
      (q.size() != 4 || std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) -
                                 1.0) > 1e-6)) {
    ext.fail("q_BR_xyzw", "expected a unit quaternion [x, y, z, w]");
  }
  ext.required("p_BR_B", T_BR.p_BS_B);
  ext.finish();
  config::MapReader radar = top.map("radar", true);
  params.doppler_noise_std_mps.reset();  // a recording states its own, or none (real data)
  params.read(radar);
  radar.finish();
  top.finish();
  throwIfAny(diag);
  T_BR.q_BS = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
}

void infoYamlFrom(const YAML::Node& root, config::Diagnostics& diag, DatasetInfo& info) {
  throwIfAny(diag);  // the file itself: missing, not a file, not YAML
  config::MapReader r(root, "", diag);
  r.optional("name", info.name);
  r.optional("seed", info.seed);
  r.optional("drift_variant", info.drift_variant, config::oneOf({"final", "return_to_start"}));
  double x = 0.0;
  if (r.optional("length_m", x, config::nonNegative())) info.length_m = x;
  if (r.optional("duration_s", x, config::nonNegative())) info.duration_s = x;
  config::MapReader estimator = r.map("estimator");
  readEstimatorSettings(estimator, info.estimator);
  config::MapReader faults = r.map("faults");
  readFaultSettings(faults, info.faults);
  r.finish();
  throwIfAny(diag);
}

}  // namespace

void readCamchain(const std::string& path, PinholeIntrinsics& k, SensorExtrinsics& T_BC) {
  config::Diagnostics diag(path);
  camchainFrom(config::loadYamlFile(path, diag), diag, k, T_BC);
}

void parseCamchain(const std::string& text,
                   const std::string& label,
                   PinholeIntrinsics& k,
                   SensorExtrinsics& T_BC) {
  config::Diagnostics diag(label);
  camchainFrom(config::parseYamlString(text, diag), diag, k, T_BC);
}

void readImuYaml(const std::string& path, ImuCalibration& imu) {
  config::Diagnostics diag(path);
  imuYamlFrom(config::loadYamlFile(path, diag), diag, imu);
}

void parseImuYaml(const std::string& text, const std::string& label, ImuCalibration& imu) {
  config::Diagnostics diag(label);
  imuYamlFrom(config::parseYamlString(text, diag), diag, imu);
}

void readRadarYaml(const std::string& path, sensors::RadarParams& params, SensorExtrinsics& T_BR) {
  config::Diagnostics diag(path);
  radarYamlFrom(config::loadYamlFile(path, diag), diag, params, T_BR);
}

void parseRadarYaml(const std::string& text,
                    const std::string& label,
                    sensors::RadarParams& params,
                    SensorExtrinsics& T_BR) {
  config::Diagnostics diag(label);
  radarYamlFrom(config::parseYamlString(text, diag), diag, params, T_BR);
}

void readInfoYaml(const std::string& path, DatasetInfo& info) {
  config::Diagnostics diag(path);
  infoYamlFrom(config::loadYamlFile(path, diag), diag, info);
}

void parseInfoYaml(const std::string& text, const std::string& label, DatasetInfo& info) {
  config::Diagnostics diag(label);
  infoYamlFrom(config::parseYamlString(text, diag), diag, info);
}

}  // namespace rvio::sim::dataset
