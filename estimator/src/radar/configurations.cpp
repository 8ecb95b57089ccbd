#include "rvio/estimator/radar/configurations.h"

namespace rvio::estimator::radar {

OdometryConfig OdometryConfig::preset(const std::string& name) {
  OdometryConfig c;
  c.name = name;
  c.radar = RadarFusionConfig::preset(name);  // throws for unknown names
  c.estimator.vision.enabled = name != "rio";
  c.syncFilterLayout();
  return c;
}

void OdometryConfig::syncFilterLayout() {
  estimator.filter.radar_block = radar.mode != RadarMode::kOff && radar.estimate_extrinsics;
}

void readOdometryConfig(config::MapReader& r, OdometryConfig& out) {
  std::string name = out.name;
  if (r.optional("configuration", name, config::oneOf({"rio", "vio", "radvio", "rrxio"}))) {
    out = OdometryConfig::preset(name);
  }
  readOdometrySettings(r, out);
}

void readOdometrySettings(config::MapReader& r, OdometryConfig& out) {
  config::MapReader radar = r.map("radar");
  readRadarFusionConfig(radar, out.radar);
  radar.finish();
  readEstimatorConfig(r, out.estimator);  // finishes r
  out.syncFilterLayout();
}

OdometryConfig loadOdometryConfig(const std::string& path) {
  config::Diagnostics diag(path);
  const YAML::Node root = config::loadYamlFile(path, diag);
  OdometryConfig out;
  if (root) {
    config::MapReader r(root, "", diag);
    readOdometryConfig(r, out);
  }
  diag.throwIfAny();
  return out;
}

void attachRadarFusion(Estimator& estimator,
                       const std::shared_ptr<RadarFusion>& fusion,
                       RadarScanObserver observer) {
  estimator.setRadarHandler(
      [fusion, observer](Filter& filter, const ImuBuffer& imu, const RadarScan& scan, Health&) {
        // the facade has propagated the state to the scan's mid-chirp time
        const Eigen::Vector3d omega_bar_B = imu.interpolate(filter.state().t_ns).gyr_B;
        const RadarScanReport report = fusion->update(filter.state(), scan, omega_bar_B);
        if (observer) observer(scan, report);
        if (!report.processed) return false;
        if (fusion->config().mode == RadarMode::kEgoVelocity) {
          return report.velocity_update && *report.velocity_update == UpdateStatus::kAccepted;
        }
        return report.doppler.accepted > 0;
      });
  if (fusion->config().voxel_depth_init) {
    const PinholeIntrinsics camera = estimator.config().camera;
    estimator.setDepthInitializer(
        [fusion, camera](const FilterState& x, const Vec3& bearing_C) -> std::optional<DepthPrior> {
          const std::optional<double> d = fusion->featureDistance(x, bearing_C, camera);
          if (!d) return std::nullopt;
          return DepthPrior{*d, fusion->config().voxel_depth_inv_distance_var_factor};
        });
  }
}

Odometry makeOdometry(const OdometryConfig& config) {
  Odometry out{Estimator(config.estimator),
               std::make_shared<RadarFusion>(config.radar, config.estimator.filter.radar)};
  attachRadarFusion(out.estimator, out.radar);
  return out;
}

}  // namespace rvio::estimator::radar
