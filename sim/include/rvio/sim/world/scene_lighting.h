// Run-time lighting of a MuJoCo model from LightingSettings (mujoco-notes §3): the scene's lights
// "scene_light_<k>" dimmed or off, the headlight as ambient + viewpoint light, an onboard
// spotlight named kOnboardLightName on the quadrotor. True darkness keeps one light active at
// zero intensity (with no active light GL lights everything with its default ambient 0.2).
#pragma once

#include <string>
#include <vector>

#include "rvio/sensors/camera/camera_image_model.h"
#include "rvio/sensors/camera/camera_settings.h"

struct mjModel_;
struct mjData_;

namespace rvio::sim {

inline constexpr const char* kOnboardLightName = "onboard_light";

/// MJCF of the onboard spotlight, to be placed inside the quadrotor's body at the camera, with
/// the body-frame position and direction of the camera's optical axis. Inactive until enabled.
std::string onboardLightXml(const double pos_B[3], const double dir_B[3]);

class SceneLighting {
 public:
  /// Remembers the model's scene-light intensities as the "scale 1" values.
  explicit SceneLighting(mjModel_* model);
  /// Applies the settings; throws std::invalid_argument if the onboard light is enabled but the
  /// model has none.
  void apply(const sensors::LightingSettings& settings);
  int sceneLightCount() const { return static_cast<int>(scene_lights_.size()); }
  /// The light of the scene's lights (as applied) that reaches the point p_I, unoccluded as the
  /// renderer draws it without shadows: their ambient part as uniform, their diffuse part as
  /// directional light, each with its GL attenuation and spot factor; `data` gives the lights'
  /// poses (after mj_kinematics / mj_camlight).
  sensors::FogIllumination fogIllumination(const mjData_* data, const double p_I[3]) const;

 private:
  struct Light {
    int id;
    float diffuse[3], ambient[3], specular[3];
  };
  mjModel_* model_;
  std::vector<Light> scene_lights_;
  int onboard_id_ = -1;
};

}  // namespace rvio::sim
