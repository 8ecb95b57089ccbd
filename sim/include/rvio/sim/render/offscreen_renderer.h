// Off-screen rendering of one MuJoCo camera through OSMesa (llvmpipe): headless, no GPU.
//
// Settings chosen for speed (mujoco-notes §1): no multisampling, no shadows unless asked, an
// off-screen buffer of exactly the camera's size. The renderer owns its GL context, mjvScene and
// mjrContext; it makes the context current on every call, so it may be used from any one thread
// at a time. It renders from its own copy of the model, whose visual settings and lights it may
// change (model()) without touching the physics; mjData of the original model fit it.
//
// Camera geometry: MuJoCo cameras look along their -z with +y up; the OpenCV camera frame C has
// z forward and y down, so R_{mjcam,C} = diag(1, -1, -1). The renderer sets the camera's fovy
// from the intrinsics (square pixels, principal point at the image centre).
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "rvio/core/messages.h"

struct mjModel_;
struct mjData_;

namespace rvio::sim {

struct RenderOptions {
  bool shadows = false;
  double near_m = 0.05;  ///< clipping planes, metres (MuJoCo scales its own by stat.extent)
  double far_m = 200.0;
  bool skybox = false;  ///< MuJoCo's skybox (slow: ~10 ms at 720x540; sky is painted instead)
  /// Tessellation of builtin shapes (cylinders, spheres): the scene is vertex-bound, so this is
  /// the main speed knob (mujoco-notes §1). Applied when the renderer is made.
  int slices = 10;
  int stacks = 2;
  /// GL exponential fog e^{-density z}; density 0: off. Colour as a gray level in [0, 1].
  double gl_fog_density = 0.0;
  double gl_fog_gray = 0.75;
};

struct RenderedFrame {
  cv::Mat gray;     ///< CV_8UC1, top row first
  cv::Mat depth_m;  ///< CV_32FC1 z-depth along the optical axis, m; +inf where nothing was hit
};

class OffscreenRenderer {
 public:
  /// Copies `model` and sets, in the copy, the camera's fovy and the visual settings read when a
  /// GL context is made (offscreen buffer size, offsamples 0, shadow size); throws
  /// std::invalid_argument for an unknown camera or intrinsics MuJoCo cannot render (non-square
  /// pixels, off-centre principal point), std::runtime_error if no GL context can be created.
  OffscreenRenderer(const mjModel_* model, const std::string& camera_name,
                    const PinholeIntrinsics& k, const RenderOptions& options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders the camera at the poses of `data` (call mj_forward or mj_kinematics + mj_camlight
  /// first). Fills `out.depth_m` only if `with_depth`.
  void render(mjData_* data, RenderedFrame& out, bool with_depth);

  RenderOptions& options() { return options_; }
  /// The renderer's own model copy (lights, visual settings may be changed between frames).
  mjModel_* model() { return model_; }
  const PinholeIntrinsics& intrinsics() const { return k_; }
  int cameraId() const;

 private:
  struct Gl;
  mjModel_* model_;
  PinholeIntrinsics k_;
  RenderOptions options_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace rvio::sim
