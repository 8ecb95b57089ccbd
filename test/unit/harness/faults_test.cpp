// The `faults:` section and the FaultInjector on a synthetic stream: what each fault does to the
// messages, that the same seed damages the same messages, and that time offsets keep the stream in
// arrival order.
#include <gtest/gtest.h>

#include <cmath>

#include "rvio/sim/stream/faults.h"
#include "rvio/sim/harness/scenario.h"

namespace {

using namespace rvio;
using namespace rvio::sim;

const std::string kBase = R"(name: f
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [1, 0, 1]]}
)";

FaultSettings parseFaults(const std::string& faults_yaml) {
  return parseScenario(kBase + "faults:\n" + faults_yaml, "test.yaml").faults;
}

std::string errorOf(const std::string& faults_yaml) {
  try {
    parseFaults(faults_yaml);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

// Records what reaches the estimators, checking arrival order like the run's fan-out.
struct Recorder : MessageSink {
  MessageFanOut order_check;
  struct Nothing : MessageSink {
    void onImu(const ImuSample&) override {}
    void onImage(const Image&) override {}
    void onRadar(const RadarScan&) override {}
  } nothing;
  std::vector<ImuSample> imu;
  std::vector<Image> images;
  std::vector<RadarScan> scans;
  Recorder() { order_check.add("nothing", &nothing); }
  void onImu(const ImuSample& m) override {
    order_check.onImu(m);
    imu.push_back(m);
  }
  void onImage(const Image& m) override {
    order_check.onImage(m);
    images.push_back(m);
  }
  void onRadar(const RadarScan& m) override {
    order_check.onRadar(m);
    scans.push_back(m);
  }
};

// 10 s: IMU at 200 Hz, camera at 20 Hz (a gradient image), radar at 10 Hz, in stream order.
void feed(MessageSink& sink) {
  cv::Mat gray(12, 16, CV_8UC1);
  for (int r = 0; r < gray.rows; ++r) {
    for (int c = 0; c < gray.cols; ++c) gray.at<uint8_t>(r, c) = static_cast<uint8_t>(10 * c + r);
  }
  const TimeNs chirp = 18'400'000;
  for (TimeNs t = 0; t <= 10 * kNsPerSecond; t += 5'000'000) {
    ImuSample s;
    s.t_ns = t;
    s.acc_B = Eigen::Vector3d(0, 0, 9.81);
    sink.onImu(s);
    if (t > 0 && t % 50'000'000 == 0) sink.onImage(Image{t, gray});
    if (t > 0 && t % 100'000'000 == 0) {  // arrives at mid-chirp
      RadarScan scan;
      scan.t_ns = t - chirp / 2;
      scan.chirp_duration_ns = chirp;
      scan.points.push_back(RadarPoint{});
      sink.onRadar(scan);
    }
  }
}

TEST(Faults, SectionReadsAndRoundTrips) {
  const Scenario s = parseScenario(kBase + R"(faults:
  seed: 9
  camera_blackout: {start_s: 2, end_s: 4, mode: drop}
  radar_outage: {start_s: 1, end_s: 3}
  drop: {imu: 0.01, radar: 0.2}
  duplicate: {camera: 0.3}
  time_offset_s: {camera: 0.02, radar: -0.03}
)", "test.yaml");
  const FaultSettings& f = s.faults;
  EXPECT_TRUE(f.any());
  EXPECT_EQ(*f.seed, 9u);
  EXPECT_EQ(f.camera_blackout_mode, "drop");
  EXPECT_DOUBLE_EQ(f.camera_blackout->end_s, 4.0);
  EXPECT_DOUBLE_EQ(f.radar_outage->start_s, 1.0);
  EXPECT_DOUBLE_EQ(f.drop_probability[kFaultRadar], 0.2);
  EXPECT_DOUBLE_EQ(f.duplicate_probability[kFaultCamera], 0.3);
  EXPECT_DOUBLE_EQ(f.time_offset_s[kFaultRadar], -0.03);
  // written back in config.yaml and read again to the same settings
  const std::string yaml = scenarioToYaml(s);
  const Scenario again = parseScenario(yaml, "again.yaml");
  EXPECT_EQ(scenarioToYaml(again), yaml);
  EXPECT_DOUBLE_EQ(again.faults.time_offset_s[kFaultCamera], 0.02);
  EXPECT_FALSE(parseScenario(kBase, "none.yaml").faults.any());
  EXPECT_EQ(scenarioToYaml(parseScenario(kBase, "none.yaml")).find("faults"), std::string::npos);
}

TEST(Faults, BadSectionsNameKeyAndWhatIsAllowed) {
  EXPECT_NE(errorOf("  drop: {camera: 1.5}\n").find("'faults.drop.camera' must be a number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(errorOf("  time_offset_s: {imu: 0.1}\n").find("'faults.time_offset_s.imu' is not a known key"),
            std::string::npos);
  EXPECT_NE(errorOf("  time_offset_s: {camera: 1}\n").find("[-0.25, 0.25]"), std::string::npos);
  EXPECT_NE(errorOf("  radar_outage: {start_s: 3}\n").find("'faults.radar_outage.end_s' is required"),
            std::string::npos);
  EXPECT_NE(errorOf("  camera_blackout: {start_s: 3, end_s: 4, mode: grey}\n").find("black, drop"),
            std::string::npos);
  EXPECT_NE(errorOf("  freeze: 1\n").find("allowed here: camera_blackout"), std::string::npos);
}

TEST(Faults, NoFaultsPassEverythingThroughUnchanged) {
  Recorder clean, through;
  feed(clean);
  FaultInjector injector(FaultSettings{}, 1, through);
  feed(injector);
  injector.finish();
  EXPECT_EQ(through.imu.size(), clean.imu.size());
  EXPECT_EQ(through.images.size(), clean.images.size());
  EXPECT_EQ(through.scans.size(), clean.scans.size());
  EXPECT_TRUE(injector.counts().empty());
}

TEST(Faults, BlackoutOutageDropsAndDuplicatesAreCountedAndSeeded) {
  FaultSettings f = parseFaults(R"(  camera_blackout: {start_s: 2, end_s: 4}
  radar_outage: {start_s: 5, end_s: 7}
  drop: {imu: 0.1, camera: 0.1, radar: 0.1}
  duplicate: {imu: 0.1, camera: 0.1, radar: 0.1}
)");
  Recorder clean, out, again;
  feed(clean);
  FaultInjector injector(f, 5, out);
  feed(injector);
  injector.finish();
  const FaultCounts& c = injector.counts();
  EXPECT_EQ(c.at("camera_blackout_images"), 40);  // 2 s at 20 Hz
  EXPECT_EQ(c.at("radar_outage_scans"), 20);      // 2 s at 10 Hz
  for (const char* k : {"dropped_imu", "dropped_camera", "dropped_radar", "duplicated_imu",
                        "duplicated_camera", "duplicated_radar"}) {
    EXPECT_GT(c.count(k) ? c.at(k) : 0, 0) << k;
  }
  EXPECT_EQ(out.imu.size(), clean.imu.size() - c.at("dropped_imu") + c.at("duplicated_imu"));
  EXPECT_EQ(out.images.size(),
            clean.images.size() - c.at("dropped_camera") + c.at("duplicated_camera"));
  EXPECT_EQ(out.scans.size(), clean.scans.size() - c.at("radar_outage_scans") -
                                  c.at("dropped_radar") + c.at("duplicated_radar"));
  int black = 0;
  for (const Image& im : out.images) {
    double lo, hi;
    cv::minMaxLoc(im.gray, &lo, &hi);
    const bool in_blackout = im.t_ns >= 2 * kNsPerSecond && im.t_ns < 4 * kNsPerSecond;
    EXPECT_EQ(hi == 0, in_blackout) << im.t_ns;
    black += hi == 0;
  }
  EXPECT_GT(black, 30);
  for (const RadarScan& s : out.scans) {
    EXPECT_FALSE(s.t_ns >= 5 * kNsPerSecond && s.t_ns < 7 * kNsPerSecond) << s.t_ns;
  }
  // same seed, same damage; another seed, other messages
  FaultInjector same(f, 5, again);
  feed(same);
  same.finish();
  EXPECT_EQ(same.counts(), c);
  Recorder other_out;
  f.seed = 6;
  FaultInjector other(f, 5, other_out);
  feed(other);
  other.finish();
  EXPECT_NE(other.counts(), c);
}

TEST(Faults, TimeOffsetsShiftStampsAndKeepTheStreamOrdered) {
  const FaultSettings f = parseFaults("  time_offset_s: {camera: -0.02, radar: 0.07}\n");
  Recorder clean, out;
  feed(clean);
  FaultInjector injector(f, 1, out);
  feed(injector);  // Recorder's fan-out throws if the order breaks
  EXPECT_LT(out.imu.size(), clean.imu.size());  // held back by the largest offset ...
  injector.finish();
  ASSERT_EQ(out.imu.size(), clean.imu.size());  // ... and all released at the end
  ASSERT_EQ(out.images.size(), clean.images.size());
  ASSERT_EQ(out.scans.size(), clean.scans.size());
  for (size_t i = 0; i < out.images.size(); ++i) {
    EXPECT_EQ(out.images[i].t_ns, clean.images[i].t_ns - 20'000'000);
  }
  for (size_t i = 0; i < out.scans.size(); ++i) {
    EXPECT_EQ(out.scans[i].t_ns, clean.scans[i].t_ns + 70'000'000);
  }
  EXPECT_EQ(injector.counts().at("shifted_camera"), static_cast<int64_t>(clean.images.size()));
}

}  // namespace
