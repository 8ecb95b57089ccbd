#include <algorithm>
#include <stdexcept>

#include "estimator_run.h"
#include "rvio/sim/pipeline/configuration_run.h"

namespace rvio::sim {

const std::vector<std::string>& paperConfigurationNames() {
  static const std::vector<std::string> names{"rio", "vio", "radvio", "rrxio"};
  return names;
}

const std::vector<std::string>& knownConfigurationNames() {
  static const std::vector<std::string> names{"rio", "vio", "radvio", "rrxio", "imu"};
  return names;
}

std::unique_ptr<ConfigurationRun> makeConfigurationRun(const std::string& name,
                                                       const DatasetCalibration& calibration,
                                                       const EstimatorSettings& settings) {
  const auto& known = knownConfigurationNames();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument("unknown configuration '" + name + "' (allowed: " + list + ")");
  }
  if (name == "imu") return makeStrapdownRun();
  const bool needs_camera = name == "vio" || name == "radvio";
  const bool needs_radar = name != "vio";
  if (needs_camera && !calibration.camera) {
    throw std::runtime_error(name + " needs a camera and the run has none");
  }
  if (needs_radar && !calibration.radar) {
    throw std::runtime_error(name + " needs a radar and the run has none");
  }
  return makeEstimatorRun(name, calibration, settings);
}

}  // namespace rvio::sim
