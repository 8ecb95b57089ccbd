// The predefined sweeps (docs/sweeps-and-faults.md): short flights, six values each.
#include "rvio/sim/harness/sweep.h"

namespace rvio::sim {

const std::vector<SweepPreset>& sweepPresets() {
  static const std::vector<SweepPreset> presets = [] {
    std::vector<SweepPreset> p;
    const auto add = [&p](const char* name, const char* description, const char* base,
                          const char* parameter, std::vector<std::string> values,
                          std::vector<std::pair<std::string, std::string>> fixed) {
      SweepPreset s;
      s.name = name;
      s.description = description;
      s.spec.base_file = base;
      s.spec.parameter = parameter;
      s.spec.values = std::move(values);
      s.spec.fixed = std::move(fixed);
      s.spec.duration_s = 30.0;
      s.spec.name = std::string("sweep_") + name;
      p.push_back(std::move(s));
    };
    add("speed", "field1's path at 2-12 m/s, across the radar's +-4 m/s Doppler limit",
        "scenarios/field1.yaml", "trajectory.speed_mps", {"2", "4", "6", "8", "10", "12"}, {});
    add("reflectivity", "field1 at 3 m/s (inside the Doppler limit), ground reflectivity from "
        "normal (0.3) to very low (0.01)", "scenarios/field1.yaml",
        "scene.params.ground_reflectivity", {"0.3", "0.15", "0.08", "0.04", "0.02", "0.01"},
        {{"trajectory.speed_mps", "3"}});
    add("fog", "indoor_fog1's loop, fog visibility from clear (0: no fog) to 2 m",
        "scenarios/indoor_fog1.yaml", "sensors.camera.fog.visibility_m",
        {"0", "20", "10", "5", "3", "2"}, {});
    add("darkness", "indoor_dark1 (room lights off), onboard light intensity from 1 to 0 "
        "(0 = indoor_dark2's total darkness)", "scenarios/indoor_dark1.yaml",
        "sensors.camera.lighting.onboard_light.intensity", {"1", "0.5", "0.25", "0.1", "0.03", "0"},
        {});
    add("ambient", "indoor_dark1's path with the room lights on and no onboard light, room light "
        "scale from 1 to 0", "scenarios/indoor_dark1.yaml",
        "sensors.camera.lighting.scene_light_scale", {"1", "0.5", "0.25", "0.1", "0.03", "0"},
        {{"sensors.camera.lighting.scene_lights", "true"},
         {"sensors.camera.lighting.onboard_light.enabled", "false"}});
    return p;
  }();
  return presets;
}

const SweepPreset& sweepPreset(const std::string& name) {
  std::string known;
  for (const SweepPreset& p : sweepPresets()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw SweepError("--preset: unknown sweep '" + name + "' (allowed: " + known + ")");
}

}  // namespace rvio::sim
