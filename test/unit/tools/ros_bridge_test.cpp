// `radvio ros-bridge` with a real ROS 1 master and radvio_node as the external node (docs/ros.md):
// the bridge scores the node as it scores the built-in radvio, and nothing is dropped. The master
// is started here on a free port (ROS_MASTER_URI), so no global service is needed.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "rvio/eval/run_metrics.h"
#include "rvio/process/process.h"
#include "support/files.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;
using rvio::test_support::radvio;
using rvio::test_support::readFile;

const fs::path kTmp = fs::path(RVIO_TEST_TMP_DIR) / "ros_bridge";
const std::string kShort = std::string(RVIO_SOURCE_DIR) + "/test/data/scenarios/pipeline_short.yaml";

// A TCP port on the loopback that nothing listens on now.
int freePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(s);
  return ntohs(a.sin_port);
}

bool listening(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

rvio::process::SpawnOptions logTo(const std::string& file) {
  rvio::process::SpawnOptions o;
  o.output = rvio::process::Output::toFile((kTmp / file).string());
  return o;
}

size_t lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

// A ROS master of this test alone, on a free loopback port; its children find it through the
// environment.
class RosMaster : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!RVIO_WITH_ROS) GTEST_SKIP() << "radvio built without ROS 1";
    fs::remove_all(kTmp);
    fs::create_directories(kTmp);
    port_ = freePort();
    ::setenv("ROS_MASTER_URI", ("http://127.0.0.1:" + std::to_string(port_)).c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::setenv("ROS_HOME", (kTmp / "ros_home").c_str(), 1);  // logs stay in the test's folder
    master_.emplace(rvio::process::spawn({"rosmaster", "--core", "-p", std::to_string(port_)},
                                         logTo("master.log")));
    for (int i = 0; i < 200 && !listening(port_); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_TRUE(listening(port_)) << readFile((kTmp / "master.log").string());
  }
  void TearDown() override {
    if (master_) {
      master_->kill(SIGINT);
      master_->wait();
    }
  }
  int port_ = 0;
  std::optional<rvio::process::Child> master_;
};

TEST_F(RosMaster, BridgeScoresRadvioNodeAsTheBuiltInRadvio) {
  const std::string node_exe = (fs::path(RVIO_RADVIO_EXE).parent_path() / "radvio_node").string();
  rvio::process::Child node =
      rvio::process::spawn({node_exe, "--odometry-topic", "/radvio/odometry"},
                           logTo("node.log"));
  const auto r = radvio({"ros-bridge", kShort, "--odometry-topic", "/radvio/odometry", "--name",
                         "radvio_node", "--configs", "radvio", "--out", (kTmp / "runs").string()});
  node.kill(SIGINT);
  const int node_exit = node.wait();
  ASSERT_EQ(r.exit_code, 0) << r.output << "\nnode:\n" << readFile((kTmp / "node.log").string());
  EXPECT_EQ(node_exit, 0) << readFile((kTmp / "node.log").string());  // 1: it dropped a message
  const fs::path run = kTmp / "runs/pipeline_short";
  const rvio::eval::RunMetrics m = rvio::eval::readRunMetrics((run / "metrics.json").string());
  const auto* builtin = m.find("radvio");
  const auto* external = m.find("radvio_node");
  ASSERT_TRUE(builtin && external);
  ASSERT_TRUE(builtin->ape_m && external->ape_m);
  // the same stream in the same order: the same estimates, but for message timing (none here)
  EXPECT_NEAR(*external->ape_m, *builtin->ape_m, 1e-6);
  EXPECT_EQ(lines(readFile((run / "radvio_node.tum").string())),
            lines(readFile((run / "radvio.tum").string())));  // nothing dropped
  EXPECT_GT(lines(readFile((run / "radvio.tum").string())), 100u);
}

}  // namespace

namespace {

TEST(RosBridge, NoMasterIsAClearError) {
  if (!RVIO_WITH_ROS) {
    const auto r = radvio({"ros-bridge", kShort, "--odometry-topic", "/radvio/odometry"});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("built without ROS 1"), std::string::npos) << r.output;
    return;
  }
  const fs::path home = fs::path(RVIO_TEST_TMP_DIR) / "ros_bridge_no_master";  // not kTmp: the
  fs::create_directories(home);                            // fixture's case runs in parallel
  const std::string uri = "http://127.0.0.1:" + std::to_string(freePort());
  ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
  ::setenv("ROS_HOME", home.c_str(), 1);
  const auto r = radvio({"ros-bridge", kShort, "--odometry-topic", "/radvio/odometry"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no ROS master at " + uri), std::string::npos) << r.output;
}

}  // namespace
