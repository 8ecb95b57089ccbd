// radvio ros-bridge SCENARIO --odometry-topic T: flies a scenario, publishes its sensors live on a
// ROS 1 master (the layout's topics, /clock), scores the nav_msgs/Odometry an external node
// publishes on T beside the built-in configurations (docs/ros.md).
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "command.h"
#include "option_checks.h"
#include "run_common.h"

#if RVIO_WITH_ROS
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>

#include <atomic>
#include <fstream>
#include <mutex>
#include <thread>

#include "rvio/eval/results_table.h"
#include "rvio/ros/bag_layout.h"
#include "rvio/ros/messages.h"
#include "rvio/sim/harness/live_run.h"
#include "rvio/sim/stream/dataset_files.h"
#endif

namespace rvio::tools {
namespace {

struct BridgeArgs {
  std::string scenario_file, odometry_topic, out = "runs";
  std::string name = "external";
  std::string configs = "rio,vio,radvio,rrxio";
  std::optional<std::string> bag_config;
  std::optional<uint64_t> seed;
  double real_time_factor = 0.0, max_lag_s = 0.5, wait_s = 30.0;
  bool no_figures = false;
};

#if RVIO_WITH_ROS

// What the external node publishes on the odometry topic.
class OdometryCollector {
 public:
  void onOdometry(const nav_msgs::Odometry::ConstPtr& m) {
    eval::StampedPose p;
    p.t_ns = ros1::nanoseconds(m->header.stamp);
    const auto& q = m->pose.pose.orientation;
    p.p_IB_I = {m->pose.pose.position.x, m->pose.pose.position.y, m->pose.pose.position.z};
    p.q_IB = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!poses_.empty() && p.t_ns <= poses_.back().t_ns) return;  // one pose per stamp
    poses_.push_back(p);
    latest_ns_ = p.t_ns;
  }
  TimeNs latestNs() const { return latest_ns_; }
  eval::Trajectory poses() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return poses_;
  }

 private:
  mutable std::mutex mutex_;
  eval::Trajectory poses_;
  std::atomic<TimeNs> latest_ns_{INT64_MIN};
};

// Publishes the stream on /clock and the layout's topics, paced: never faster than the real-time
// factor (0: as fast as the node follows), and never more than max_lag ahead of the node's
// newest estimate (waiting at most wait_s each time).
class Publisher : public sim::MessageSink {
 public:
  Publisher(ros::NodeHandle& nh, const ros1::BagLayout& layout,
            const sim::DatasetCalibration& calibration, const BridgeArgs& args,
            const OdometryCollector& node)
      : layout_(layout), calibration_(calibration), args_(args), node_(node) {
    clock_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 1000);
    imu_ = nh.advertise<sensor_msgs::Imu>(layout.topics.imu, 100000);
    if (calibration.camera) {
      image_ = nh.advertise<sensor_msgs::Image>(layout.topics.image, 10000);
      info_ = nh.advertise<sensor_msgs::CameraInfo>(layout.topics.camera_info, 10000);
    }
    if (calibration.radar) radar_ = nh.advertise<sensor_msgs::PointCloud2>(layout.topics.radar, 10000);
  }

  /// Waits until a node subscribes to every sensor topic; throws naming the first that has none.
  void waitForSubscribers() const {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(args_.wait_s);
    for (const ros::Publisher* p : {&imu_, &image_, &radar_}) {
      if (!*p) continue;
      while (p->getNumSubscribers() == 0) {
        if (ros::WallTime::now() > deadline || !ros::ok()) {
          throw std::runtime_error("no node subscribed to " + p->getTopic() + " within " +
                                   std::to_string(args_.wait_s) + " s");
        }
        ros::WallDuration(0.01).sleep();
      }
    }
  }

  void onImu(const ImuSample& m) override {
    pace(sim::arrivalNs(m));
    imu_.publish(ros1::imuMessage(m, layout_.frames.body, calibration_.imu));
  }
  void onImage(const Image& m) override {
    pace(sim::arrivalNs(m));
    const sensor_msgs::Image img = ros1::imageMessage(m, layout_.frames.camera);
    image_.publish(img);
    info_.publish(ros1::cameraInfoMessage(*calibration_.camera, img));
  }
  void onRadar(const RadarScan& m) override {
    pace(sim::arrivalNs(m));
    radar_.publish(ros1::cloudMessage(m, layout_.radar_fields, layout_.frames.radar));
  }

  uint64_t stalls() const { return stalls_; }
  TimeNs lastNs() const { return last_ns_; }

 private:
  void pace(TimeNs t_ns) {
    if (first_ns_ == INT64_MIN) {
      first_ns_ = t_ns;
      wall0_ = ros::WallTime::now();
    }
    if (args_.real_time_factor > 0) {
      const ros::WallTime due =
          wall0_ + ros::WallDuration((t_ns - first_ns_) * 1e-9 / args_.real_time_factor);
      const ros::WallTime now = ros::WallTime::now();
      if (due > now) (due - now).sleep();
    }
    // the node is more than max_lag behind: wait for it (it has estimated once at least)
    const auto lag_ns = static_cast<TimeNs>(args_.max_lag_s * 1e9);
    if (node_.latestNs() != INT64_MIN || t_ns - first_ns_ > 5 * lag_ns) {
      const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(args_.wait_s);
      while (!gave_up_ && t_ns - node_.latestNs() > lag_ns && ros::ok()) {
        if (ros::WallTime::now() > deadline) {
          ++stalls_;
          gave_up_ = true;  // a node that stopped: the flight goes on without waiting
          break;
        }
        ros::WallDuration(0.0005).sleep();
      }
    }
    rosgraph_msgs::Clock clock;
    clock.clock = ros1::rosTime(t_ns);
    clock_.publish(clock);
    last_ns_ = t_ns;
  }

  ros1::BagLayout layout_;
  sim::DatasetCalibration calibration_;
  const BridgeArgs& args_;
  const OdometryCollector& node_;
  ros::Publisher clock_, imu_, image_, info_, radar_;
  TimeNs first_ns_ = INT64_MIN, last_ns_ = 0;
  ros::WallTime wall0_;
  uint64_t stalls_ = 0;
  bool gave_up_ = false;
};

std::string cell(std::optional<double> v, const char* format) {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, *v);
  return buf;
}

int runBridge(const BridgeArgs& args) {
  const auto configs = configurationList(args.configs);
  sim::Scenario scenario = sim::loadScenario(args.scenario_file);
  if (args.seed) scenario.seed = *args.seed;
  const ros1::BagLayout layout = args.bag_config ? ros1::readBagLayout(*args.bag_config) : ros1::BagLayout{};
  const sim::DatasetCalibration calibration = sim::scenarioCalibration(scenario);

  int argc = 0;
  ros::init(argc, nullptr, "radvio_bridge", ros::init_options::NoSigintHandler);
  if (!ros::master::check()) {
    throw std::runtime_error("no ROS master at " + ros::master::getURI() +
                             " (start roscore, or set ROS_MASTER_URI)");
  }
  ros::NodeHandle nh;
  nh.setParam("/use_sim_time", true);
  OdometryCollector collector;
  const ros::Subscriber sub = nh.subscribe(args.odometry_topic, 100000,
                                           &OdometryCollector::onOdometry, &collector,
                                           ros::TransportHints().tcpNoDelay());
  ros::AsyncSpinner spinner(1);
  spinner.start();

  // the calibration for radvio_node (latched), as a bag carries it
  sim::DatasetInfo info;
  info.name = scenario.name;
  info.seed = scenario.seed;
  info.estimator = scenario.estimator;
  const sim::DatasetFilesText text = sim::datasetFilesText(info, calibration);
  std::vector<ros::Publisher> latched;
  for (const auto& [part, content] : {std::pair{"imu_yaml", &text.imu_yaml},
                                      std::pair{"camchain_yaml", &text.camchain_yaml},
                                      std::pair{"radar_yaml", &text.radar_yaml},
                                      std::pair{"dataset_yaml", &text.dataset_yaml}}) {
    latched.push_back(
        nh.advertise<std_msgs::String>(layout.topics.calibration_prefix + "/" + part, 1, true));
    std_msgs::String s;
    s.data = *content;
    latched.back().publish(s);
  }

  Publisher publisher(nh, layout, calibration, args, collector);
  std::printf("ros-bridge: waiting for a node on %s (%s)\n", layout.topics.imu.c_str(),
              ros::master::getURI().c_str());
  std::fflush(stdout);
  publisher.waitForSubscribers();
  sim::RunPipeline pipeline(configs, calibration, scenario.estimator);
  pipeline.addPassenger("ros", &publisher);
  const sim::FlightRecord flight = sim::flyScenario(scenario, pipeline);
  pipeline.finish();
  // the node's last estimates
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(args.wait_s);
  TimeNs last_estimate = INT64_MIN;
  for (const eval::ConfigurationOutput& o : pipeline.outputs()) {
    if (!o.estimate.empty()) last_estimate = std::max(last_estimate, o.estimate.back().t_ns);
  }
  while (collector.latestNs() < last_estimate && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.01).sleep();
  }
  spinner.stop();

  const sim::DatasetInfo flown = sim::datasetInfo(scenario, flight);
  eval::RunOutput run =
      sim::runOutput(scenario.name, flown, flight.calibration, flight.ground_truth, flight.realTimeFactor());
  run.configurations = pipeline.outputs();
  eval::ConfigurationOutput external;
  external.name = args.name;
  external.estimate = collector.poses();
  run.configurations.push_back(external);
  const std::string dir = args.out + "/" + scenario.name;
  const eval::RunMetrics m = eval::writeRunFolder(dir, run);
  eval::writeResultsTable({m}, dir);
  // the paper's table has the four built-in columns: the external node gets its own table
  std::ofstream table(dir + "/results.md", std::ios::app);
  table << "\n## ros-bridge: the external node beside the built-in configurations\n\n"
           "| configuration | status | APE [m] | RPE 10 m [m] | drift [cm/m] | estimates |\n"
           "| --- | --- | ---: | ---: | ---: | ---: |\n";
  for (size_t i = 0; i < m.configurations.size(); ++i) {
    const eval::ConfigurationMetrics& c = m.configurations[i];
    const size_t poses = i < run.configurations.size() ? run.configurations[i].estimate.size() : 0;
    const std::string line = "| " + c.name + " | " + (c.failed ? "failed" : "ok") + " | " +
                             cell(c.ape_m, "%.4f") + " | " + cell(c.rpe10_m, "%.4f") + " | " +
                             cell(c.drift_cm_per_m, "%.3f") + " | " + std::to_string(poses) + " |";
    table << line << "\n";
    std::printf("  %s\n", line.c_str());
  }
  std::printf("ros-bridge: %s: %zu estimates on %s; the bridge waited past %.1f s for it %llu "
              "times; %.1f s flown in %.1f s wall\n  run folder: %s\n",
              args.name.c_str(), external.estimate.size(), args.odometry_topic.c_str(), args.wait_s,
              static_cast<unsigned long long>(publisher.stalls()), flight.duration_s, flight.wall_s,
              dir.c_str());
  ros::shutdown();
  return publisher.stalls() > 0 ? 1 : 0;
}

#else

int runBridge(const BridgeArgs&) {
  throw std::runtime_error("this radvio was built without ROS 1 (install the ROS packages with "
                           "tools/setup and configure with -DRVIO_WITH_ROS=ON)");
}

#endif

CommandRun defineRosBridge(CLI::App& cmd) {
  auto args = std::make_shared<BridgeArgs>();
  cmd.footer("Fly a scenario and publish its sensors live on the running ROS 1 master\n"
             "(ROS_MASTER_URI): the layout's topics (default: the released RadVIO's), /clock\n"
             "(use_sim_time), the calibration latched on /radvio/calibration/*. Scores the\n"
             "nav_msgs/Odometry of the node publishing on --odometry-topic beside the built-in\n"
             "configurations: DIR/<scenario>/ as radvio run writes it (docs/ros.md).");
  addScenarioArgument(cmd, args->scenario_file, "the scenario file");
  cmd.add_option("--odometry-topic", args->odometry_topic, "the external node's estimates")
      ->required()
      ->type_name("TOPIC");
  cmd.add_option("--name", args->name, "the external node's name in the results table")
      ->capture_default_str();
  addConfigurationsOption(cmd, args->configs);
  cmd.add_option("--out", args->out, "folder for the run folder")->type_name("DIR")->capture_default_str();
  cmd.add_option("--bag-config", args->bag_config, "the topics, fields and frames (a layout file)")
      ->type_name("MAP.yaml");
  addSeedOption(cmd, args->seed);
  cmd.add_option("--real-time-factor", args->real_time_factor,
                 "publish at most this many times faster than real time (0: as fast\n"
                 "as the node follows)")
      ->capture_default_str();
  cmd.add_option("--max-lag-s", args->max_lag_s,
                 "simulated seconds the stream may run ahead of the node's newest\n"
                 "estimate before the bridge waits for it")
      ->capture_default_str();
  cmd.add_option("--wait-s", args->wait_s,
                 "wall seconds to wait for a subscriber, for a lagging node, and for\n"
                 "the last estimates; a wait that runs out is counted (exit 1)")
      ->capture_default_str();
  return [args] { return runBridge(*args); };
}

const CommandRegistration reg{"ros-bridge", &defineRosBridge};

}  // namespace
}  // namespace rvio::tools
