// bench_render: frames per second of the off-screen camera in each scene at 720x540 and 360x270,
// with the project's render settings, and the FAST corners (threshold 20) of the first frame.
//   bench_render [--frames N] [--save DIR] [--scene NAME] [--set key=value]... [--dark]
//                [--onboard] [--fog VISIBILITY_M]
//   (--save writes the first camera frame of each case as PNG; --set overrides a scene parameter;
//    --dark: all lights off, 20 ms, 12 dB; --onboard: dark plus the onboard light)
#include <mujoco/mujoco.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <map>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "rvio/scenes/scene.h"
#include "rvio/sensors/camera/camera_settings.h"
#include "rvio/sim/render/camera_imager.h"
#include "rvio/sim/world/world.h"

namespace {

const double kLightPos[3] = {0.05, 0, 0}, kLightDir[3] = {1, 0, 0};

// a scene with a free-flying camera rig (mocap body) looking along world +x
std::string rigXml(const rvio::scenes::SceneXml& scene) {
  return "<mujoco><size nuser_geom=\"1\"/><statistic extent=\"" + std::to_string(scene.extent_m) +
         "\"/><asset>" + scene.assets + "</asset><worldbody>" + scene.worldbody +
         "<body name=\"rig\" mocap=\"true\"><camera name=\"cam0\" xyaxes=\"0 -1 0 0 0 1\"/>" +
         rvio::sim::onboardLightXml(kLightPos, kLightDir) + "</body></worldbody></mujoco>";
}

double cpuMs() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Case {
  const char* scene;
  double x, y, z;
};

}  // namespace

int main(int argc, char** argv) {
  int frames = 60;
  std::string save, only;
  bool dark = false, onboard = false;
  double fog_m = 0;
  std::map<std::string, double> params;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    if (a == "--save" && i + 1 < argc) save = argv[++i];
    if (a == "--scene" && i + 1 < argc) only = argv[++i];
    if (a == "--dark") dark = true;
    if (a == "--onboard") dark = onboard = true;
    if (a == "--fog" && i + 1 < argc) fog_m = std::atof(argv[++i]);
    if (a == "--set" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const size_t eq = kv.find('=');
      if (eq != std::string::npos) params[kv.substr(0, eq)] = std::atof(kv.c_str() + eq + 1);
    }
  }
  const Case cases[] = {{"forest", 0, 0.3, 1.5}, {"indoor", 3.5, 3, 1.4}, {"fog_rooms", 4.5, 4, 1.5},
                        {"field", 0, 0, 2.5}};
  std::printf("render: RGB only; camera: the whole chain (RGB + depth, sky, fog, noise);\n"
              "ms = wall time per frame, cpu = process CPU time per frame (all threads; the\n"
              "better figure on a loaded machine); fast20: FAST corners (threshold 20) of the\n"
              "first frame; cells16: cells of a 4x4 grid holding at least one\n");
  std::printf("%-10s %-8s %8s %8s %8s %8s %8s %8s %8s %8s\n", "scene", "res", "render", "fps",
              "camera", "fps", "cpu_r", "cpu_c", "fast20", "cells16");
  for (const Case& c : cases) {
    if (!only.empty() && only != c.scene) continue;
    rvio::scenes::SceneSpec spec;
    spec.type = c.scene;
    spec.seed = 1;
    if (!only.empty()) spec.params = params;
    const rvio::scenes::SceneXml scene = rvio::scenes::generateScene(spec);
    const rvio::sim::MjModelPtr model = rvio::sim::loadModelFromString(rigXml(scene));
    mjModel* m = model.get();
    rvio::sim::applySceneTextures(scene, m);
    const rvio::sim::MjDataPtr data = rvio::sim::makeData(m);
    mjData* d = data.get();
    for (const int w : {720, 360}) {
      rvio::sensors::CameraSettings cs;
      cs.width = w;
      cs.height = w * 3 / 4;
      if (dark) {
        cs.lighting.ambient = cs.lighting.headlight = cs.lighting.sky = 0;
        cs.lighting.scene_lights = false;
        cs.lighting.onboard.enabled = onboard;
        cs.exposure.exposure_ms = 20;
        cs.exposure.gain_db = 12;
      }
      cs.fog.visibility_m = fog_m;
      rvio::sim::CameraImager cam(m, "cam0", cs, 1);
      rvio::sim::RenderedFrame f;
      double total_ms = 0, chain_ms = 0, total_cpu = 0, chain_cpu = 0;
      int corners = 0, cells = 0;
      for (int k = -3; k < frames; ++k) {
        d->mocap_pos[0] = c.x + 0.02 * std::max(k, 0);
        d->mocap_pos[1] = c.y;
        d->mocap_pos[2] = c.z;
        mj_forward(m, d);
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpuMs();
        cam.renderer().render(d, f, false);
        const auto t1 = std::chrono::steady_clock::now();
        const double c1 = cpuMs();
        f.gray = cam.renderImage(d, static_cast<uint64_t>(std::max(k, 0)));
        const auto t2 = std::chrono::steady_clock::now();
        const double c2 = cpuMs();
        if (k >= 0) {
          total_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
          chain_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
          total_cpu += c1 - c0;
          chain_cpu += c2 - c1;
        }
        if (k == 0) {
          std::vector<cv::KeyPoint> kps;
          cv::FAST(f.gray, kps, 20, true);
          corners = static_cast<int>(kps.size());
          bool hit[16] = {};
          for (const auto& kp : kps) {
            hit[static_cast<int>(4 * kp.pt.y / f.gray.rows) * 4 + static_cast<int>(4 * kp.pt.x / f.gray.cols)] = true;
          }
          for (bool h : hit) cells += h;
          if (!save.empty()) {
            cv::imwrite(save + "/" + c.scene + "_" + std::to_string(w) + ".png", f.gray);
          }
        }
      }
      const double ms = total_ms / frames, chain = chain_ms / frames;
      std::printf("%-10s %4dx%-3d %8.2f %8.1f %8.2f %8.1f %8.2f %8.2f %8d %8d\n", c.scene,
                  cs.width, cs.height, ms, 1000.0 / ms, chain, 1000.0 / chain, total_cpu / frames,
                  chain_cpu / frames, corners, cells);
    }
  }
  return 0;
}
