// The estimator facade as a ConfigurationRun (private to configuration_factory.cpp).
#pragma once

#include "rvio/sim/pipeline/configuration_run.h"

namespace rvio::sim {

/// Throws std::runtime_error for a configuration the facade cannot run yet.
std::unique_ptr<ConfigurationRun> makeEstimatorRun(const std::string& name,
                                                   const DatasetCalibration& calibration,
                                                   const EstimatorSettings& settings);

}  // namespace rvio::sim
