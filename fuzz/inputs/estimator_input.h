// One input of the `estimator_config` fuzz target (and of FuzzRegressions.EstimatorConfig): the
// `--estimator-config` file, checked as loadOdometryOverrides checks it, over the preset of every
// configuration. Returns normally for an accepted or refused file (ConfigError).
#pragma once

#include <string>

#include "rvio/config/yaml_config.h"
#include "rvio/estimator/odometry_config.h"
#include "rvio/estimator/odometry_overrides.h"

namespace rvio::fuzz {

inline void estimatorConfigInput(const std::string& text) {
  estimator::OdometryOverrides overrides;
  overrides.file = "fuzz.yaml";
  config::Diagnostics diag(overrides.file);
  overrides.root = config::parseYamlString(text, diag);
  if (!diag.ok()) return;
  for (const char* name : {"rio", "vio", "radvio", "rrxio"}) {
    estimator::OdometryConfig config = estimator::OdometryConfig::preset(name);
    try {
      estimator::applyOdometryOverrides(overrides, config);
    } catch (const config::ConfigError& e) {
      (void)e.what();
    }
  }
}

}  // namespace rvio::fuzz
