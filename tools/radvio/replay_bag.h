// radvio replay BAG.bag [--bag-config MAP.yaml]: a ROS 1 bag as the recording (docs/ros.md).
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#if RVIO_WITH_ROS
#include "rvio/ros/bag_reader.h"
#endif

namespace rvio::tools {

/// Calls replay(open) with `open` returning a std::unique_ptr<ros1::BagReader> of `bag` in the
/// layout of `bag_config` (default: the radvio layout); returns replay's exit code. Throws
/// std::runtime_error "bad bag: ..." for a bad bag or layout file, and when radvio was built
/// without ROS 1.
template <typename Replay>
int replayBag(const std::string& bag, const std::optional<std::string>& bag_config,
              Replay&& replay) {
#if RVIO_WITH_ROS
  try {
    const ros1::BagLayout layout =
        bag_config ? ros1::readBagLayout(*bag_config) : ros1::BagLayout{};
    return replay([&] { return std::make_unique<ros1::BagReader>(bag, layout); });
  } catch (const ros1::BagError& e) {
    throw std::runtime_error(std::string("bad bag: ") + e.what());
  }
#else
  (void)bag_config;
  (void)replay;
  throw std::runtime_error(bag + ": this radvio was built without ROS 1 (install the ROS packages "
                           "with tools/setup and configure with -DRVIO_WITH_ROS=ON)");
#endif
}

}  // namespace rvio::tools
