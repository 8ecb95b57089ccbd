#include "rvio/estimator/odometry_overrides.h"

#include <optional>

#include "rvio/config/yaml_config.h"
#include "rvio/estimator/odometry_config.h"

namespace rvio::estimator {
namespace {

const char* const kConfigurationNames[] = {"rio", "vio", "radvio", "rrxio"};

}  // namespace

OdometryOverrides loadOdometryOverrides(const std::string& path) {
  OdometryOverrides out;
  out.file = path;
  config::Diagnostics diag(path);
  out.root = config::loadYamlFile(path, diag);
  diag.throwIfAny();
  for (const char* name : kConfigurationNames) {
    OdometryConfig preset = OdometryConfig::preset(name);
    applyOdometryOverrides(out, preset);
  }
  return out;
}

void applyOdometryOverrides(const OdometryOverrides& overrides, OdometryConfig& config) {
  if (overrides.empty()) return;
  config::Diagnostics diag(overrides.file);
  config::MapReader top(overrides.root, "", diag);
  std::optional<config::MapReader> own;  // read after the keys for all, so that it wins
  for (const char* name : kConfigurationNames) {
    if (config.name == name) {
      own.emplace(top.map(name));
    } else {
      top.raw(name);  // checked when that configuration is built (and by loadOdometryOverrides)
    }
  }
  readOdometrySettings(top, config);
  if (own) readOdometrySettings(*own, config);
  diag.throwIfAny();
}

}  // namespace rvio::estimator
