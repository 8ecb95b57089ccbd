#include "rvio/sim/world/scene_lighting.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rvio::sim {

std::string onboardLightXml(const double pos_B[3], const double dir_B[3]) {
  std::ostringstream x;
  x << "<light name=\"" << kOnboardLightName << "\" mode=\"fixed\" directional=\"false\" pos=\""
    << pos_B[0] << " " << pos_B[1] << " " << pos_B[2] << "\" dir=\"" << dir_B[0] << " " << dir_B[1]
    << " " << dir_B[2]
    << "\" cutoff=\"30\" exponent=\"8\" diffuse=\"0 0 0\" specular=\"0 0 0\" ambient=\"0 0 0\" "
       "active=\"false\" castshadow=\"false\"/>";
  return x.str();
}

SceneLighting::SceneLighting(mjModel* model) : model_(model) {
  for (int i = 0; i < model->nlight; ++i) {
    const char* name = mj_id2name(model, mjOBJ_LIGHT, i);
    if (!name) continue;
    const std::string n(name);
    if (n == kOnboardLightName) onboard_id_ = i;
    if (n.rfind("scene_light_", 0) != 0) continue;
    Light l{i, {}, {}, {}};
    for (int c = 0; c < 3; ++c) {
      l.diffuse[c] = model->light_diffuse[3 * i + c];
      l.ambient[c] = model->light_ambient[3 * i + c];
      l.specular[c] = model->light_specular[3 * i + c];
    }
    scene_lights_.push_back(l);
  }
}

void SceneLighting::apply(const sensors::LightingSettings& s) {
  mjModel* m = model_;
  const float scale = s.scene_lights ? static_cast<float>(s.scene_light_scale) : 0.0f;
  for (const Light& l : scene_lights_) {
    m->light_active[l.id] = scale > 0.0f;
    for (int c = 0; c < 3; ++c) {
      m->light_diffuse[3 * l.id + c] = scale * l.diffuse[c];
      m->light_ambient[3 * l.id + c] = scale * l.ambient[c];
      m->light_specular[3 * l.id + c] = scale * l.specular[c];
    }
  }
  // the headlight stays active, at zero intensity when dark (see the header)
  m->vis.headlight.active = 1;
  for (int c = 0; c < 3; ++c) {
    m->vis.headlight.ambient[c] = static_cast<float>(s.ambient);
    m->vis.headlight.diffuse[c] = static_cast<float>(s.headlight);
    m->vis.headlight.specular[c] = static_cast<float>(0.5 * s.headlight);
  }
  const sensors::OnboardLightSettings& o = s.onboard;
  if (o.enabled && onboard_id_ < 0) {
    throw std::invalid_argument(std::string("lighting: onboard light enabled but the model has no "
                                            "light '") + kOnboardLightName + "'");
  }
  if (onboard_id_ >= 0) {
    const int i = onboard_id_;
    m->light_active[i] = o.enabled;
    m->light_cutoff[i] = static_cast<float>(o.cutoff_deg);
    m->light_exponent[i] = static_cast<float>(o.exponent);
    m->light_attenuation[3 * i + 0] =
        static_cast<float>(sensors::OnboardLightSettings::kAttenuationConstant);
    m->light_attenuation[3 * i + 1] = 0.0f;
    m->light_attenuation[3 * i + 2] = static_cast<float>(o.attenuation_quadratic);
    for (int c = 0; c < 3; ++c) {
      m->light_diffuse[3 * i + c] = o.enabled ? static_cast<float>(o.intensity) : 0.0f;
      m->light_specular[3 * i + c] = o.enabled ? static_cast<float>(0.3 * o.intensity) : 0.0f;
      m->light_ambient[3 * i + c] = 0.0f;
    }
  }
}

sensors::FogIllumination SceneLighting::fogIllumination(const mjData* data,
                                                        const double p_I[3]) const {
  const mjModel* m = model_;
  // gray as the renderer's RGB -> gray conversion weighs the channels
  const auto gray = [](const float* c) { return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]; };
  sensors::FogIllumination light;
  for (const Light& l : scene_lights_) {
    const int i = l.id;
    if (!m->light_active[i]) continue;
    double factor = 1.0;  // attenuation x spot; directional lights have neither
    if (!m->light_directional[i]) {
      double v[3], d2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        v[c] = p_I[c] - data->light_xpos[3 * i + c];
        d2 += v[c] * v[c];
      }
      const double d = std::sqrt(d2);
      const float* att = m->light_attenuation + 3 * i;
      factor = 1.0 / std::max(att[0] + att[1] * d + att[2] * d2, 1e-9);
      if (m->light_cutoff[i] < 180.0f && d > 0.0) {
        const double* dir = data->light_xdir + 3 * i;
        const double c = (v[0] * dir[0] + v[1] * dir[1] + v[2] * dir[2]) / d;
        factor *= c >= std::cos(m->light_cutoff[i] * M_PI / 180.0)
                      ? std::pow(std::max(c, 0.0), m->light_exponent[i])
                      : 0.0;
      }
    }
    light.uniform += factor * gray(m->light_ambient + 3 * i);
    light.directional += factor * gray(m->light_diffuse + 3 * i);
  }
  return light;
}

}  // namespace rvio::sim
