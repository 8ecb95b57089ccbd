// Readers and writers of the scenario's sections (private to the loader).
#pragma once

#include <yaml-cpp/yaml.h>

#include "rvio/config/yaml_config.h"
#include "rvio/sim/harness/scenario.h"

namespace rvio::sim {

void readTrajectorySettings(config::MapReader& section, TrajectorySettings& out);
void writeTrajectorySettings(YAML::Emitter& out, const TrajectorySettings& settings);

/// `base_dir` resolves a relative scene file; the scene is also built once to check it.
void readSceneSettings(config::MapReader& section, SceneSettings& out, const std::string& base_dir);
void writeSceneSettings(YAML::Emitter& out, const SceneSettings& settings);

void readQuadrotorParams(config::MapReader& section, QuadrotorParams& out);
void writeQuadrotorParams(YAML::Emitter& out, const QuadrotorParams& params);
void readControllerGains(config::MapReader& section, ControllerGains& out);
void writeControllerGains(YAML::Emitter& out, const ControllerGains& gains);

}  // namespace rvio::sim
