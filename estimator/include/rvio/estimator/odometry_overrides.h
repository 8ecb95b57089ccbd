// Overrides of the configurations' settings from one YAML file (`radvio run/replay/suite
// --estimator-config FILE`), applied over a configuration's settings:
//
//   max_features: 30                       # estimator keys (estimator_config.h) and `radar:`
//   radar: {doppler: {noise_variance: 0.01}}   # (readRadarFusionConfig): every configuration
//   radvio:                                # rio / vio / radvio / rrxio: that configuration only,
//     vision: {fast_threshold: 8}          # applied after the keys for all
//
// There is no `configuration:` key: the configuration is the one being built. Every problem (an
// unknown key, a wrong type, a value out of range) is a config::ConfigError naming the file,
// line, column and dotted key, e.g. "radvio.vision.fast_threshold".
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace rvio::estimator {

struct OdometryConfig;

struct OdometryOverrides {
  std::string file;  ///< named in every error
  YAML::Node root;   ///< null: nothing to override

  bool empty() const { return !root; }
};

/// Loads `path` and checks it over the preset of every configuration, so that a bad key is an
/// error now, not when a configuration is built. Throws config::ConfigError.
OdometryOverrides loadOdometryOverrides(const std::string& path);

/// Applies the keys for all configurations, then those under `config.name`. Throws
/// config::ConfigError.
void applyOdometryOverrides(const OdometryOverrides& overrides, OdometryConfig& config);

}  // namespace rvio::estimator
