// radvio record SCENARIO --format rosbag: the flight as a ROS 1 bag (docs/ros.md).
#pragma once

#include <optional>
#include <string>

#include "rvio/sim/harness/scenario.h"

namespace rvio::tools {

/// Flies `scenario` into the bag `out` in the layout of `bag_config` (a --bag-config file;
/// default: the "radvio" layout) and prints a summary line; returns the exit code. Throws on bad
/// input (the bag cannot be written, a bad --bag-config), and when radvio was built without ROS.
int recordRosbag(const sim::Scenario& scenario, const std::string& out,
                 const std::optional<std::string>& bag_config);

}  // namespace rvio::tools
