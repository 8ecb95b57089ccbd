#include "rvio/estimator/odometry_config.h"

namespace rvio::estimator {

using radar::RadarFusionConfig;
using radar::RadarMode;

OdometryConfig OdometryConfig::preset(const std::string& name) {
  OdometryConfig c;
  c.name = name;
  c.radar = RadarFusionConfig::preset(name);  // throws for unknown names
  c.estimator.vision.enabled = name != "rio";
  c.syncFilterLayout();
  return c;
}

OdometryConfig OdometryConfig::preset(const std::string& name, const EstimatorConfig& estimator) {
  OdometryConfig c = preset(name);
  const bool vision = c.estimator.vision.enabled;
  c.estimator = estimator;
  c.estimator.vision.enabled = vision;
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

}  // namespace rvio::estimator
