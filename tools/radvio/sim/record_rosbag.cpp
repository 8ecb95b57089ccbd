#include "record_rosbag.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "rvio/sim/harness/live_run.h"
#if RVIO_WITH_ROS
#include "rvio/ros/bag_writer.h"
#endif

namespace rvio::tools {

#if RVIO_WITH_ROS
int recordRosbag(const sim::Scenario& scenario, const std::string& out,
                 const std::optional<std::string>& bag_config) {
  const ros1::BagLayout layout = bag_config ? ros1::readBagLayout(*bag_config) : ros1::BagLayout{};
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  ros1::BagWriter bag(out, sim::scenarioCalibration(scenario), layout);
  const sim::FlightRecord flight = sim::flyScenario(scenario, bag);
  for (const sim::GroundTruthState& g : flight.ground_truth) bag.addGroundTruth(g);
  bag.finish(sim::datasetInfo(scenario, flight));
  std::printf("%s: %.1f s flown in %.1f s wall (%.2fx real time); %llu IMU samples, %llu images, "
              "%llu radar scans; %llu messages, %.1f MB\n",
              out.c_str(), flight.duration_s, flight.wall_s, flight.realTimeFactor(),
              static_cast<unsigned long long>(flight.imu_samples),
              static_cast<unsigned long long>(flight.images),
              static_cast<unsigned long long>(flight.radar_scans),
              static_cast<unsigned long long>(bag.messages()),
              std::filesystem::file_size(out) / 1e6);
  return 0;
}
#else
int recordRosbag(const sim::Scenario&, const std::string&, const std::optional<std::string>&) {
  throw std::runtime_error("--format rosbag: this radvio was built without ROS 1 (install the "
                           "ROS packages with tools/setup and configure with -DRVIO_WITH_ROS=ON)");
}
#endif

}  // namespace rvio::tools
