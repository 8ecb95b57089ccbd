#include "rvio/estimator/radar/radar_fusion.h"

#include <stdexcept>

namespace rvio::estimator::radar {

std::string toString(RadarMode mode) {
  switch (mode) {
    case RadarMode::kOff:
      return "off";
    case RadarMode::kDopplerPerPoint:
      return "doppler";
    case RadarMode::kEgoVelocity:
      return "ego_velocity";
  }
  return "unknown";
}

RadarFusionConfig RadarFusionConfig::preset(const std::string& name) {
  RadarFusionConfig c;
  if (name == "radvio") return c;
  if (name == "rio") {
    c.voxel_depth_init = false;  // no image features to initialise
    return c;
  }
  if (name == "vio") {
    c.mode = RadarMode::kOff;
    c.estimate_extrinsics = false;
    c.voxel_depth_init = false;
    return c;
  }
  if (name == "rrxio") {
    c.mode = RadarMode::kEgoVelocity;
    c.estimate_extrinsics = false;  // the paper's evaluation fixes them for RRxIO
    c.voxel_depth_init = false;     // RRxIO does not use the range
    return c;
  }
  throw std::invalid_argument("unknown configuration '" + name +
                              "'; allowed: rio, vio, radvio, rrxio");
}

void readRadarFusionConfig(config::MapReader& r, RadarFusionConfig& c) {
  using config::nonNegative;
  using config::positive;
  std::string mode = toString(c.mode);
  if (r.optional("mode", mode, config::oneOf({"off", "doppler", "ego_velocity"}))) {
    c.mode = mode == "off"       ? RadarMode::kOff
             : mode == "doppler" ? RadarMode::kDopplerPerPoint
                                 : RadarMode::kEgoVelocity;
  }
  r.optional("estimate_extrinsics", c.estimate_extrinsics);
  config::MapReader g = r.map("extrinsics_excitation");
  g.optional("min_bearing_spread", c.extrinsics_excitation.min_bearing_spread,
             config::range(0.0, 1.0));
  g.optional("window_scans", c.extrinsics_excitation.window_scans, config::intRange(1, 1000));
  g.finish();
  r.optional("voxel_depth_init", c.voxel_depth_init);
  r.optional("voxel_depth_inv_distance_var_factor", c.voxel_depth_inv_distance_var_factor,
             positive());
  r.optional("velocity_chi2_gate", c.velocity_chi2_gate, nonNegative());
  r.optional("voxel_prune_stride_m", c.prune_stride_m, nonNegative());

  config::MapReader d = r.map("doppler");
  d.optional("noise_variance", c.doppler.noise_variance, positive());
  d.optional("chi2_gate", c.doppler.chi2_gate, nonNegative());
  d.optional("angular_resolution_deg", c.doppler.angular_resolution_deg, config::range(0.0, 90.0));
  d.optional("max_iterations", c.doppler.max_iterations, config::intRange(1, 100));
  d.optional("range_min_m", c.doppler.filter.range_min_m, nonNegative());
  d.optional("range_max_m", c.doppler.filter.range_max_m, positive());
  double az_deg = c.doppler.filter.azimuth_max_rad * 180.0 / M_PI;
  if (d.optional("azimuth_max_deg", az_deg, config::range(0.0, 180.0))) {
    c.doppler.filter.azimuth_max_rad = az_deg * M_PI / 180.0;
  }
  double el_deg = c.doppler.filter.elevation_max_rad * 180.0 / M_PI;
  if (d.optional("elevation_max_deg", el_deg, config::range(0.0, 90.0))) {
    c.doppler.filter.elevation_max_rad = el_deg * M_PI / 180.0;
  }
  d.optional("snr_min_db", c.doppler.filter.snr_min_db);
  d.optional("gate_recovery", c.doppler.gate_recovery);
  d.optional("max_unambiguous_speed_mps", c.doppler.max_unambiguous_speed_mps);
  d.finish();

  config::MapReader v = r.map("voxel_map");
  v.optional("leaf_m", c.voxel_map.leaf_m, positive());
  v.optional("max_points_per_voxel", c.voxel_map.max_points_per_voxel, config::positiveInt());
  v.optional("min_point_spacing_m", c.voxel_map.min_point_spacing_m, nonNegative());
  v.optional("max_range_m", c.voxel_map.max_range_m, positive());
  v.optional("min_points_for_depth", c.voxel_map.min_points_for_depth, config::positiveInt());
  v.optional("patch_half_size_px", c.voxel_map.patch_half_size_px, positive());
  v.finish();

  config::MapReader e = r.map("ego_velocity");
  EgoVelocityConfig& ev = c.ego_velocity;
  e.optional("inlier_threshold_mps", ev.inlier_threshold_mps, positive());
  e.optional("outlier_probability", ev.outlier_probability, config::openRange(0.0, 1.0));
  e.optional("success_probability", ev.success_probability, config::openRange(0.0, 1.0));
  e.optional("max_condition_number", ev.max_condition_number, positive());
  e.optional("use_odr", ev.use_odr);
  e.optional("odr_min_speed_mps", ev.odr_min_speed_mps, nonNegative());
  e.optional("odr_min_inliers", ev.odr_min_inliers, config::intRange(3, 100000));
  e.optional("snr_min_db", ev.filter.snr_min_db);
  e.finish();
}

namespace {

CameraPose cameraPose(const FilterState& x) {
  return {x.nav.q_IB * x.camera.q_BS, x.nav.p_IB_I + x.nav.q_IB * x.camera.p_BS_B};
}

}  // namespace

RadarFusion::RadarFusion(RadarFusionConfig config, SensorExtrinsics radar_prior)
    : config_(std::move(config)),
      radar_prior_(radar_prior),
      map_(config_.voxel_map),
      excitation_(config_.extrinsics_excitation) {}

RadarScanReport RadarFusion::update(FilterState& x,
                                    const RadarScan& scan,
                                    const Eigen::Vector3d& omega_bar_B) {
  last_report_ = updateScan(x, scan, omega_bar_B);
  return last_report_;
}

RadarScanReport RadarFusion::updateScan(FilterState& x,
                                        const RadarScan& scan,
                                        const Eigen::Vector3d& omega_bar_B) {
  RadarScanReport report;
  if (config_.mode == RadarMode::kOff) return report;
  report.processed = true;
  depth_query_.reset();  // the map is about to change
  ++counters_.scans;
  counters_.points += static_cast<long>(scan.points.size());
  if (config_.mode == RadarMode::kEgoVelocity) {
    fuseEgoVelocity(x, scan, omega_bar_B, report);
    return report;
  }
  const bool hold = x.layout.has_radar && excitation_.holdExtrinsics(scan, config_.doppler.filter);
  report.doppler = updateDopplerScan(x, scan, omega_bar_B, radar_prior_, config_.doppler, hold);
  counters_.points_accepted += report.doppler.accepted;
  counters_.points_gated += report.doppler.gated;
  counters_.points_filtered += report.doppler.filtered;
  counters_.points_failed += report.doppler.failed;
  counters_.scans_gate_recovered += report.doppler.gate_recovered ? 1 : 0;
  counters_.scans_extrinsics_held += report.doppler.extrinsics_held ? 1 : 0;
  if (config_.voxel_depth_init && !report.doppler.inliers.empty()) {
    report.voxels_pruned = insertInliers(x, scan, report.doppler.inliers);
  }
  return report;
}

void RadarFusion::fuseEgoVelocity(FilterState& x,
                                  const RadarScan& scan,
                                  const Eigen::Vector3d& omega_bar_B,
                                  RadarScanReport& report) {
  report.ego_velocity = estimateEgoVelocity(scan, config_.ego_velocity);
  const EgoVelocityEstimate& ego = report.ego_velocity;
  if (!ego.usable()) {
    ++counters_.ego_velocity_rejected;
    return;
  }
  const SensorExtrinsics& radar = x.layout.has_radar ? x.radar : radar_prior_;
  const BodyVelocity body = bodyVelocityFromRadar(
      ego.v_R, ego.P_R, radar.q_BS, radar.p_BS_B, omega_bar_B - x.nav.gyr_bias);
  IekfOptions options;
  options.max_iterations = 1;  // linear
  options.chi2_threshold = config_.velocity_chi2_gate;
  const int dim = x.layout.dim();
  const UpdateResult result = iekfUpdate(
      x,
      body.P_B,
      [&](const FilterState& s, VecX& r, MatX& H) {
        r = s.nav.v_B - body.v_B;
        H.setZero(3, dim);
        H.block<3, 3>(0, StateLayout::kVel).setIdentity();
        return true;
      },
      options);
  report.velocity_update = result.status;
  if (result.status == UpdateStatus::kAccepted) {
    ++counters_.velocity_updates_accepted;
  } else {
    ++counters_.velocity_updates_rejected;
  }
}

int RadarFusion::insertInliers(const FilterState& x,
                               const RadarScan& scan,
                               const std::vector<int>& inliers) {
  const SensorExtrinsics& radar = x.layout.has_radar ? x.radar : radar_prior_;
  const Eigen::Matrix3d R_IB = x.nav.q_IB.toRotationMatrix();
  const Eigen::Matrix3d R_IR = R_IB * radar.q_BS.toRotationMatrix();
  const Eigen::Vector3d p_IR_I = x.nav.p_IB_I + R_IB * radar.p_BS_B;
  for (int i : inliers) map_.insert(p_IR_I + R_IR * scan.points[static_cast<size_t>(i)].p_R);
  if (last_prune_p_IB_I_ && (x.nav.p_IB_I - *last_prune_p_IB_I_).norm() < config_.prune_stride_m) {
    return 0;
  }
  last_prune_p_IB_I_ = x.nav.p_IB_I;
  return static_cast<int>(map_.pruneFarFrom(x.nav.p_IB_I));
}

std::vector<std::optional<double>> RadarFusion::featureDistances(
    const std::vector<Eigen::Vector2d>& pixels,
    const PinholeIntrinsics& camera,
    const FilterState& x) {
  if (!config_.voxel_depth_init) return std::vector<std::optional<double>>(pixels.size());
  depth_query_.reset();
  return map_.initialDistances(pixels, camera, cameraPose(x));
}

std::optional<double> RadarFusion::featureDistance(const FilterState& x,
                                                   const Eigen::Vector3d& bearing_C,
                                                   const PinholeIntrinsics& camera) {
  if (!config_.voxel_depth_init || bearing_C.z() <= 1e-9) return std::nullopt;
  if (!depth_query_ || depth_query_t_ns_ != x.t_ns) {
    depth_query_.emplace(map_, camera, cameraPose(x));
    depth_query_t_ns_ = x.t_ns;
  }
  const Eigen::Vector2d pixel(camera.fx * bearing_C.x() / bearing_C.z() + camera.cx,
                              camera.fy * bearing_C.y() / bearing_C.z() + camera.cy);
  return depth_query_->distanceAt(pixel);
}

}  // namespace rvio::estimator::radar
