// bench_radar: cost and sparsity of the ray-cast FMCW radar in the forest, indoor and field scenes.
//
//   build/release/tools/bench_radar [scans=100 [snr_at_1m_db]] | --overlay FILE.png
//
// For each scene the quadrotor is placed along a straight line at 1.5 m (yaw swinging ±30°,
// 3 m/s; in the field at 5.5 m and 11 m/s, beyond the Doppler limit, as in field1/2) and one radar frame is simulated per
// pose. Prints points per scan (mean/min/max), ms per scan with the grid-accelerated caster and
// with brute force (every geom on every ray, as mj_ray), and rays per second (thread CPU time).
// --overlay: hovers in the forest, renders one camera frame and draws the radar scan of the same
// instant on it (points coloured by radial speed, size by SNR), as a figure.
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "rvio/scenes/scene.h"
#include "rvio/sensors/radar/radar_model.h"
#include "rvio/sim/render/camera_sensor.h"
#include "rvio/sim/world/mujoco_ray_caster.h"
#include "rvio/sim/world/radar_sensor.h"
#include "rvio/sim/world/simulation.h"
#include "rvio/sim/world/mujoco_runtime.h"
#include "rvio/sim/world/world.h"

using namespace rvio;

namespace {

// thread CPU time: the machine is shared, wall time would count other processes
struct Clock {
  using time_point = double;
  static double now() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  }
};
double msSince(double t0) { return Clock::now() - t0; }

struct Case {
  std::string label;
  scenes::SceneSpec spec;
  Eigen::Vector3d start, end;
  double speed_mps;
};

// A stand-in forest when the "forest" generator is not registered: 300 trunks on flat ground.
scenes::SceneXml fallbackForest() {
  scenes::SceneSpec flat;
  flat.type = "flat";
  scenes::SceneXml xml = scenes::generateScene(flat);
  uint64_t s = 12345;
  auto next = [&s]() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < 300; ++i) {
    const double x = -50 + 100 * next(), y = -50 + 100 * next();
    if (std::abs(y) < 2.0) continue;  // keep the flight line free
    const double r = 0.12 + 0.2 * next();
    xml.worldbody += "<geom type=\"cylinder\" size=\"" + std::to_string(r) + " 5\" pos=\"" +
                     std::to_string(x) + " " + std::to_string(y) + " 5\" user=\"0.6\"/>\n";
  }
  xml.description = "fallback forest: 300 cylinders on flat ground";
  return xml;
}

scenes::SceneXml buildScene(const Case& c) {
  const auto types = scenes::sceneTypes();
  if (std::find(types.begin(), types.end(), c.spec.type) != types.end()) {
    return scenes::generateScene(c.spec);
  }
  if (c.spec.type == "forest") return fallbackForest();
  return {};
}

void run(const Case& c, int scans, const sensors::RadarParams& params) {
  const scenes::SceneXml scene = buildScene(c);
  if (scene.worldbody.empty()) {
    std::printf("%-8s scene type '%s' not available, skipped\n", c.label.c_str(),
                c.spec.type.c_str());
    return;
  }
  const sim::WorldModel world(scene, sim::QuadrotorParams{}, sim::SensorMounts{});
  const mjModel* m = world.model();
  sim::MjDataPtr data = sim::makeData(m);
  mj_forward(m, data.get());
  sim::MujocoRayCasterOptions grid_opt;
  grid_opt.exclude_body = world.quadBodyId();
  sim::MujocoRayCasterOptions brute_opt = grid_opt;
  brute_opt.use_grid = false;
  const sim::MujocoRayCaster grid(m, data.get(), grid_opt), brute(m, data.get(), brute_opt);
  const sensors::RadarModel radar(params, world.mounts().radar0, 1);

  std::vector<int> points;
  double ms_grid = 0, ms_brute = 0, ms_cast = 0;
  long rays = 0;
  const Eigen::Vector3d dir = (c.end - c.start).normalized();
  for (int k = 0; k < scans; ++k) {
    const double s = static_cast<double>(k) / std::max(1, scans - 1);
    sensors::BodyMotion motion;
    motion.p_IB_I = c.start + s * (c.end - c.start);
    const double yaw = std::atan2(dir.y(), dir.x()) + 0.5 * std::sin(0.7 * k);
    motion.q_IB = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    motion.v_IB_I = c.speed_mps * dir;
    motion.w_IB_B = {0.05, -0.1, 0.35 * std::cos(0.7 * k)};
    // put the quadrotor there, so its geoms are where the radar is (they must not be seen)
    double* qpos = data->qpos + world.quadQposAdr();
    for (int i = 0; i < 3; ++i) qpos[i] = motion.p_IB_I[i];
    qpos[3] = motion.q_IB.w(), qpos[4] = motion.q_IB.x(), qpos[5] = motion.q_IB.y(),
    qpos[6] = motion.q_IB.z();
    mj_forward(m, data.get());

    // the ray casting alone
    const Eigen::Matrix3d R_IR = (motion.q_IB * world.mounts().radar0.q_BS).toRotationMatrix();
    std::vector<Eigen::Vector3d> dirs;
    for (const auto& mu : radar.rayDirections_R()) dirs.push_back(R_IR * mu);
    std::vector<sensors::RayHit> hits;
    auto t0 = Clock::now();
    grid.castFan(motion.p_IB_I + motion.q_IB * world.mounts().radar0.p_BS_B, dirs,
                 radar.params().max_range_m, hits);
    ms_cast += msSince(t0);

    sensors::RadarScanStats stats;
    t0 = Clock::now();
    const RadarScan scan = radar.scan(0, k, motion, grid, &stats);
    ms_grid += msSince(t0);
    t0 = Clock::now();
    const RadarScan check = radar.scan(0, k, motion, brute);
    ms_brute += msSince(t0);
    if (check.points.size() != scan.points.size()) {
      std::printf("MISMATCH grid vs brute force at scan %d\n", k);
    }
    points.push_back(static_cast<int>(scan.points.size()));
    rays += stats.rays;
  }
  double mean = 0;
  for (int p : points) mean += p;
  mean /= points.size();
  std::printf("%-8s ngeom %4d  points/scan mean %6.1f min %3d max %3d  | %5ld rays/scan  "
              "grid %6.2f ms/scan (casting %5.2f ms, %5.2f Mrays/s)  brute %6.2f ms/scan  [%s]\n",
              c.label.c_str(), m->ngeom, mean, *std::min_element(points.begin(), points.end()),
              *std::max_element(points.begin(), points.end()), rays / scans, ms_grid / scans,
              ms_cast / scans, rays / (ms_cast * 1e3), ms_brute / scans, scene.description.c_str());
}

// One camera frame with the radar scan of the same instant projected onto it.
void overlay(const std::string& path) {
  scenes::SceneSpec spec{"forest", 1, {}};
  const sensors::CameraSettings cam;
  sim::SensorMounts mounts;
  mounts.cam0 = cam.extrinsics();
  const PinholeIntrinsics K = cam.intrinsics();
  mounts.cam0_width = K.width;
  mounts.cam0_height = K.height;
  mounts.cam0_fovy_deg = 2.0 * std::atan(0.5 * K.height / K.fy) * 180.0 / M_PI;
  auto world = std::make_shared<const sim::WorldModel>(buildScene({"forest", spec, {}, {}, 0}),
                                                       sim::QuadrotorParams{}, mounts);
  sim::WaypointTrajectoryOptions opt;
  opt.yaw_mode = sim::YawMode::kFixed;
  auto traj = std::make_shared<const sim::WaypointTrajectory>(
      std::vector<Eigen::Vector3d>{Eigen::Vector3d(0.0, 0.3, 1.5)}, opt);
  sim::Simulation flight(world, traj);
  // the camera frame at 1.0 s and the radar scan whose mid-chirp is 1.01 s (hovering)
  cv::Mat image;
  RadarScan scan;
  flight.add(std::make_unique<sim::CameraSensor>(cam, 1, [&](const Image& im) {
    if (im.t_ns == 1'000'000'000) image = im.gray.clone();
  }));
  flight.add(std::make_unique<sim::RadarSensor>(
      *world, sensors::RadarParams(), 1, [&](const RadarScan& s, const sensors::RadarScanStats&) {
        if (s.midChirpNs() == 1'010'000'000) scan = s;
      }));
  flight.runUntil(1'020'000'000);
  if (image.empty()) {
    std::printf("overlay: no camera frame rendered\n");
    return;
  }
  cv::Mat color;
  cv::cvtColor(image, color, cv::COLOR_GRAY2BGR);
  const SensorExtrinsics& T_BR = world->mounts().radar0;
  const SensorExtrinsics T_BC = cam.extrinsics();
  int drawn = 0;
  for (const RadarPoint& p : scan.points) {
    const Eigen::Vector3d p_B = T_BR.q_BS * p.p_R + T_BR.p_BS_B;
    const Eigen::Vector3d p_C = T_BC.q_BS.conjugate() * (p_B - T_BC.p_BS_B);
    if (p_C.z() <= 0.1) continue;
    const cv::Point px(static_cast<int>(std::lround(K.fx * p_C.x() / p_C.z() + K.cx)),
                       static_cast<int>(std::lround(K.fy * p_C.y() / p_C.z() + K.cy)));
    // blue approaching, red receding, green static; radius grows with SNR
    const double v = std::clamp(p.v_r / 1.0, -1.0, 1.0);
    const cv::Scalar colour(255 * std::max(0.0, -v), 255 * (1 - std::abs(v)), 255 * std::max(0.0, v));
    const int radius = 3 + static_cast<int>(std::clamp((p.snr_db - 12.0) / 4.0, 0.0, 6.0));
    cv::circle(color, px, radius, colour, 2, cv::LINE_AA);
    ++drawn;
  }
  cv::imwrite(path, color);
  std::printf("overlay: %s (forest, hovering; %zu radar points, %d in the image)\n", path.c_str(),
              scan.points.size(), drawn);
}

}  // namespace

int main(int argc, char** argv) {
  sim::installMujocoHandlers();
  if (argc > 2 && std::string(argv[1]) == "--overlay") {
    overlay(argv[2]);
    return 0;
  }
  const int scans = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
  sensors::RadarParams params;
  if (argc > 2) params.snr_at_1m_db = std::atof(argv[2]);
  std::printf("bench_radar: %d scans per scene, default radar parameters (64 angle bins, "
              "2 rays per bin and axis), snr_at_1m_db %.1f, Release build\n", scans,
              params.snr_at_1m_db);
  Case forest{"forest", {"forest", 1, {}}, {-40, 0.3, 1.5}, {40, 0.3, 1.5}, 3.0};
  Case indoor{"indoor", {"indoor", 1, {}}, {1.0, 3.0, 1.5}, {40.0, 3.0, 1.5}, 2.0};  // through the doors
  Case field{"field", {"field", 1, {}}, {-100, 0, 5.5}, {100, 0, 5.5}, 11.0};  // as field1/2
  for (const Case& c : {forest, indoor, field}) run(c, scans, params);
  return 0;
}
