#include "rvio/estimator/estimator_config.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "rvio/estimator/vision/image_pyramid.h"
#include "rvio/estimator/vision/patch.h"

namespace rvio::estimator {

using config::MapReader;
using config::nonNegative;
using config::positive;

namespace {

// larger than any camera the estimator is meant for (a 64-megapixel frame)
constexpr int kMaxImageSidePx = 8192;
constexpr double kMaxBorderPx = 1000.0;

void readExtrinsics(MapReader& r, const std::string& q_key, const std::string& p_key,
                    SensorExtrinsics& e) {
  Eigen::Vector4d q_xyzw(e.q_BS.x(), e.q_BS.y(), e.q_BS.z(), e.q_BS.w());
  if (r.optional(q_key, q_xyzw)) {
    if (std::abs(q_xyzw.norm() - 1.0) > 1e-3) {
      r.fail(q_key, "must be a unit quaternion [qx, qy, qz, qw] (norm 1 within 1e-3)");
    } else {
      e.q_BS = Quat(q_xyzw(3), q_xyzw(0), q_xyzw(1), q_xyzw(2)).normalized();
    }
  }
  r.optional(p_key, e.p_BS_B);
}

void readNoise(MapReader r, ProcessNoise& n) {
  std::string preset = "vn100";
  if (r.optional("preset", preset, config::oneOf({"vn100", "rovio"}))) {
    n = preset == "rovio" ? ProcessNoise::rovio() : ProcessNoise::vn100();
  }
  for (auto [key, value] : {std::pair{"pos", &n.pos}, {"vel", &n.vel}, {"att", &n.att},
                            {"acc_bias", &n.acc_bias}, {"gyr_bias", &n.gyr_bias},
                            {"cam_pos", &n.cam_pos}, {"cam_att", &n.cam_att},
                            {"radar_pos", &n.radar_pos}, {"radar_att", &n.radar_att},
                            {"bearing", &n.bearing}, {"inv_distance", &n.inv_distance}}) {
    r.optional(key, *value, nonNegative());
  }
  r.finish();
}

void readInitialCovariance(MapReader r, InitialCovariance& c) {
  for (auto [key, value] : {std::pair{"pos", &c.pos}, {"vel", &c.vel}, {"att", &c.att},
                            {"acc_bias", &c.acc_bias}, {"gyr_bias", &c.gyr_bias},
                            {"cam_pos", &c.cam_pos}, {"cam_att", &c.cam_att},
                            {"radar_pos", &c.radar_pos}, {"radar_att", &c.radar_att}}) {
    r.optional(key, *value, positive());
  }
  r.optional("yaw", c.yaw, nonNegative());
  r.finish();
}

void readVision(MapReader r, VisionConfig& v) {
  using config::intRange;
  using config::positiveInt;
  using config::range;
  r.optional("enabled", v.enabled);
  r.optional("pyramid_levels", v.pyramid_levels, intRange(1, vision::kMaxPyramidLevels));
  r.optional("patch_size", v.patch_size, intRange(vision::kPatchSize, vision::kPatchSize));
  r.optional("min_level", v.min_level, intRange(0, vision::kMaxPyramidLevels - 1));
  r.optional("max_level", v.max_level, intRange(0, vision::kMaxPyramidLevels - 1));
  r.optional("intensity_noise", v.intensity_noise, positive());
  r.optional("chi2_threshold", v.chi2_threshold, nonNegative());
  r.optional("iekf_max_iterations", v.iekf_max_iterations, intRange(1, 100));
  r.optional("iekf_stop_norm", v.iekf_stop_norm, positive());
  r.optional("use_huber", v.use_huber);
  r.optional("huber_threshold", v.huber_threshold, positive());
  r.optional("min_gain", v.min_gain, range(0.0, 1.0));
  r.optional("patch_rejection", v.patch_rejection, positive());
  r.optional("discriminativeness", v.discriminativeness);
  r.optional("discriminativeness_step", v.discriminativeness_step, positive());
  r.optional("discriminativeness_ratio", v.discriminativeness_ratio, positive());
  r.optional("patch_warping", v.patch_warping);
  r.optional("align_seed_sigma_px", v.align_seed_sigma_px, positive());
  r.optional("fast_threshold", v.fast_threshold, intRange(1, 255));
  r.optional("min_score", v.min_score, nonNegative());
  r.optional("num_buckets", v.num_buckets, intRange(2, 10000));
  r.optional("bucket_radius_px", v.bucket_radius_px, positive());
  r.optional("detect_below_fraction", v.detect_below_fraction, range(0.0, 1.0));
  r.optional("border_px", v.border_px, range(0.0, kMaxBorderPx));
  r.optional("tracking_upper", v.tracking_upper, range(0.0, 1.0));
  r.optional("tracking_lower", v.tracking_lower, range(0.0, 1.0));
  r.optional("min_good_fraction", v.min_good_fraction, range(0.0, 1.0));
  r.optional("refresh_interval_s", v.refresh_interval_s, positive());
  r.optional("refresh_min_score", v.refresh_min_score, nonNegative());
  r.optional("refresh_score_ratio", v.refresh_score_ratio, nonNegative());
  r.optional("init_distance_m", v.init_distance_m, positive());
  r.optional("init_bearing_var", v.init_bearing_var, positive());
  r.optional("init_inv_distance_var_factor", v.init_inv_distance_var_factor, positive());
  r.optional("median_max_relative_sigma", v.median_max_relative_sigma, positive());
  r.optional("median_min_features", v.median_min_features, positiveInt());
  r.optional("min_inv_distance", v.min_inv_distance, positive());
  if (v.min_level > v.max_level) r.fail("min_level", "must be <= max_level");
  if (v.max_level >= v.pyramid_levels) r.fail("max_level", "must be < pyramid_levels");
  if (v.tracking_lower > v.tracking_upper) r.fail("tracking_lower", "must be <= tracking_upper");
  r.finish();
}

}  // namespace

void EstimatorConfig::validate() const {
  std::ostringstream err;
  if (filter.max_features < 0 || filter.max_features > 200) err << "max_features in [0, 200]; ";
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0) || !(camera.fy > 0)) {
    err << "camera size and focal lengths must be positive; ";
  }
  if (vision.min_level > vision.max_level || vision.max_level >= vision.pyramid_levels ||
      vision.pyramid_levels > vision::kMaxPyramidLevels) {
    err << "need 0 <= vision.min_level <= vision.max_level < vision.pyramid_levels <= "
        << vision::kMaxPyramidLevels << "; ";
  }
  if (vision.patch_size != vision::kPatchSize) err << "vision.patch_size must be 6; ";
  if (!(imu_only_step_s >= 1e-4 && imu_only_step_s <= 1.0)) {
    err << "imu_only_step_s must be in [0.0001, 1] s; ";
  }
  if (!(max_measurement_latency_s >= 0 && max_measurement_latency_s <= 10.0)) {
    err << "max_measurement_latency_s must be in [0, 10] s; ";
  }
  if (camera.width > kMaxImageSidePx || camera.height > kMaxImageSidePx) {
    err << "camera width and height at most " << kMaxImageSidePx << " px; ";
  }
  // a border that leaves no pixel switches vision off without a word
  if (vision.enabled && !(2.0 * vision.border_px < std::min(camera.width, camera.height))) {
    const int side = std::min(camera.width, camera.height);
    err << "vision.border_px (" << vision.border_px << ") must leave pixels inside the "
        << camera.width << "x" << camera.height << " image: < " << side / 2.0 << "; ";
  }
  if (!err.str().empty()) throw std::invalid_argument("invalid estimator configuration: " + err.str());
}

void readEstimatorConfig(MapReader& r, EstimatorConfig& out) {
  r.optional("max_features", out.filter.max_features, config::intRange(0, 200));
  r.optional("estimate_camera_extrinsics", out.filter.estimate_camera_extrinsics);
  // an IMU-only output every 0.1 ms .. 1 s: a smaller step is a loop without end, a larger one
  // integrates the IMU blind for seconds
  r.optional("imu_only_step_s", out.imu_only_step_s, config::range(1e-4, 1.0));
  r.optional("max_measurement_latency_s", out.max_measurement_latency_s, config::range(0.0, 10.0));
  {
    MapReader c = r.map("camera");
    c.optional("width", out.camera.width, config::intRange(1, kMaxImageSidePx));
    c.optional("height", out.camera.height, config::intRange(1, kMaxImageSidePx));
    c.optional("fx", out.camera.fx, config::range(1e-3, 1e6));
    c.optional("fy", out.camera.fy, config::range(1e-3, 1e6));
    c.optional("cx", out.camera.cx);
    c.optional("cy", out.camera.cy);
    readExtrinsics(c, "q_BC_xyzw", "p_BC_B", out.filter.camera);
    c.finish();
  }
  readNoise(r.map("process_noise"), out.filter.noise);
  readInitialCovariance(r.map("initial_covariance"), out.filter.init);
  readVision(r.map("vision"), out.vision);
  {
    MapReader h = r.map("health");
    h.optional("max_speed_mps", out.health.max_speed_mps, positive());
    h.optional("max_position_m", out.health.max_position_m, positive());
    h.optional("max_covariance", out.health.max_covariance, positive());
    h.finish();
  }
  r.finish();
}

namespace {

EstimatorConfig fromRoot(const YAML::Node& root, config::Diagnostics& diag) {
  EstimatorConfig c;
  if (diag.ok()) {
    MapReader r(root, "", diag);
    readEstimatorConfig(r, c);
  }
  diag.throwIfAny();
  return c;
}

}  // namespace

EstimatorConfig loadEstimatorConfig(const std::string& path) {
  config::Diagnostics diag(path);
  const YAML::Node root = config::loadYamlFile(path, diag);
  return fromRoot(root, diag);
}

EstimatorConfig parseEstimatorConfig(const std::string& yaml_text, const std::string& name) {
  config::Diagnostics diag(name);
  const YAML::Node root = config::parseYamlString(yaml_text, diag);
  return fromRoot(root, diag);
}

}  // namespace rvio::estimator
