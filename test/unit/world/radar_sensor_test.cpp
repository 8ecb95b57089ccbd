// The radar on the lockstep clock in a MuJoCo world; fog and darkness leave the scans unchanged.
#include "rvio/sim/world/radar_sensor.h"

#include <gtest/gtest.h>

#include "rvio/scenes/scene.h"
#include "rvio/sim/world/mujoco_runtime.h"
#include "rvio/sim/world/simulation.h"
#include "rvio/sim/world/world.h"

namespace rvio::sim {
namespace {

// flat ground plus a wall 8 m ahead of the origin; `lights` lets a variant switch them off
scenes::SceneXml wallScene(bool lights) {
  scenes::SceneSpec spec;
  spec.type = "flat";
  scenes::SceneXml xml = scenes::generateScene(spec);
  if (!lights) {
    const size_t at = xml.worldbody.find("<light");
    xml.worldbody = xml.worldbody.substr(0, at);
  }
  xml.worldbody +=
      "<geom name=\"wall\" type=\"box\" size=\"0.1 6 3\" pos=\"8 0 2\" user=\"1.0\"/>\n";
  return xml;
}

struct Recorder {
  std::vector<RadarScan> scans;
  std::vector<sensors::RadarScanStats> stats;
};

Recorder hoverAndRecord(const scenes::SceneXml& scene, double seconds, uint64_t seed = 3) {
  auto world = std::make_shared<const WorldModel>(scene, QuadrotorParams{}, SensorMounts{});
  WaypointTrajectoryOptions opt;
  opt.yaw_mode = YawMode::kFixed;
  auto traj = std::make_shared<const WaypointTrajectory>(
      std::vector<Eigen::Vector3d>{Eigen::Vector3d(0, 0, 1.5)}, opt);
  Simulation sim(world, traj);
  Recorder rec;
  sim.add(
      std::make_unique<RadarSensor>(*world,
                                    sensors::RadarParams(),
                                    seed,
                                    [&rec](const RadarScan& s, const sensors::RadarScanStats& st) {
                                      rec.scans.push_back(s);
                                      rec.stats.push_back(st);
                                    }));
  sim.runUntil(static_cast<TimeNs>(seconds * kNsPerSecond));
  return rec;
}

TEST(RadarSensor, TenHertzFramesStampedAtFrameStartWithMidChirpOnAStep) {
  installMujocoHandlers();
  const Recorder rec = hoverAndRecord(wallScene(true), 1.0);
  ASSERT_EQ(rec.scans.size(), 10u);
  for (size_t k = 0; k < rec.scans.size(); ++k) {
    EXPECT_EQ(rec.scans[k].chirp_duration_ns, 18'400'000);
    EXPECT_EQ(rec.scans[k].midChirpNs(), 10'000'000 + static_cast<TimeNs>(k) * 100'000'000);
    EXPECT_EQ(rec.scans[k].t_ns, 800'000 + static_cast<TimeNs>(k) * 100'000'000);
  }
}

TEST(RadarSensor, SeesTheWallNotTheQuadrotor) {
  installMujocoHandlers();
  const Recorder rec = hoverAndRecord(wallScene(true), 0.5);
  ASSERT_FALSE(rec.scans.empty());
  const RadarScan& scan = rec.scans.back();
  const sensors::RadarParams params;
  bool wall_ahead = false;
  for (const RadarPoint& p : scan.points) {
    EXPECT_GE(p.p_R.norm(), 0.5) << "a return from the quadrotor's own geoms";
    // hovering: every radial speed is within a Doppler bin or two of zero
    EXPECT_LE(std::abs(p.v_r), 2 * params.doppler_resolution_mps + 1e-9);
    // the wall face is at x = 7.9 in the world; the radar at x ≈ 0.1, z ≈ 1.47
    if (std::abs(p.p_R.x() - 7.8) < 0.2 && std::abs(p.p_R.y()) < 1.0) wall_ahead = true;
  }
  EXPECT_TRUE(wall_ahead);
  EXPECT_GT(rec.stats.back().rays, 1000);
}

TEST(RadarSensor, DarknessLeavesScansByteIdentical) {
  installMujocoHandlers();
  const Recorder lit = hoverAndRecord(wallScene(true), 0.5);
  const Recorder dark = hoverAndRecord(wallScene(false), 0.5);
  ASSERT_EQ(lit.scans.size(), dark.scans.size());
  size_t points = 0;
  for (size_t k = 0; k < lit.scans.size(); ++k) {
    ASSERT_EQ(lit.scans[k].points.size(), dark.scans[k].points.size());
    for (size_t i = 0; i < lit.scans[k].points.size(); ++i) {
      const RadarPoint &a = lit.scans[k].points[i], &b = dark.scans[k].points[i];
      EXPECT_EQ(a.p_R, b.p_R);
      EXPECT_EQ(a.v_r, b.v_r);
      EXPECT_EQ(a.snr_db, b.snr_db);
      ++points;
    }
  }
  EXPECT_GT(points, 0u);
}

TEST(RadarSensor, RadarSiteIsTheMountedExtrinsics) {
  installMujocoHandlers();
  auto world =
      std::make_shared<const WorldModel>(wallScene(true), QuadrotorParams{}, SensorMounts{});
  MjDataPtr data = makeData(world->model());
  mj_forward(world->model(), data.get());
  const BodyTruth truth = readBodyTruth(*world, data.get(), 0);
  const Eigen::Vector3d expected = truth.p_IB_I + truth.q_IB * world->mounts().radar0.p_BS_B;
  const int site = world->radar0SiteId();
  const Eigen::Map<const Eigen::Vector3d> site_pos(data->site_xpos + 3 * site);
  EXPECT_LT((site_pos - expected).norm(), 1e-9);
}

}  // namespace
}  // namespace rvio::sim
