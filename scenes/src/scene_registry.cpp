#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "generators.h"
#include "rvio/scenes/scene.h"

namespace rvio::scenes {

namespace {
std::map<std::string, SceneGenerator>& registry() {
  // the built-in generators; registerScene() adds more at run time
  static std::map<std::string, SceneGenerator> generators = {
      {"flat", &flatScene},     {"forest", &forestScene}, {"indoor", &indoorScene},
      {"fog_rooms", &fogRoomsScene}, {"field", &fieldScene},
  };
  return generators;
}
}  // namespace

bool registerScene(const std::string& type, SceneGenerator generator) {
  registry()[type] = generator;
  return true;
}

std::vector<std::string> sceneTypes() {
  std::vector<std::string> names;
  for (const auto& kv : registry()) names.push_back(kv.first);
  return names;
}

SceneXml generateScene(const SceneSpec& spec) {
  const auto it = registry().find(spec.type);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : sceneTypes()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown scene type '" + spec.type + "'; known: " + known);
  }
  return it->second(spec);
}

double param(const SceneSpec& spec, const std::string& name, double default_value) {
  const auto it = spec.params.find(name);
  return it == spec.params.end() ? default_value : it->second;
}

namespace {

struct ParamBound {
  const char* name;
  double lo, hi;
  bool whole;  ///< a count
};

// What a scene parameter may be, whatever the generator: a scene stays a few kilometres across and
// a few tens of thousands of geoms (each one is ray cast by the radar and drawn by the camera).
constexpr ParamBound kParamBounds[] = {
    {"size_m", 1.0, 10'000.0, false},        {"extent_m", 1.0, 10'000.0, false},
    {"trees", 0, 20'000, true},              {"clutter", 0, 20'000, true},
    {"objects", 0, 20'000, true},            {"furniture", 0, 1'000, true},
    {"cells_x", 1, 100, true},               {"cells_y", 1, 100, true},
    {"cell_x_m", 0.0, 1'000.0, false},       {"cell_y_m", 0.0, 1'000.0, false},
    {"height_m", 0.0, 1'000.0, false},       {"door_m", 0.0, 1'000.0, false},
    {"lane_a_m", 0.0, 10'000.0, false},      {"lane_b_m", 0.0, 10'000.0, false},
    {"lane_width_m", 0.0, 1'000.0, false},   {"treeline", 0, 1, true},
    {"reflectivity", 0.0, 100.0, false},     {"ground_reflectivity", 0.0, 100.0, false},
    {"trunk_reflectivity", 0.0, 100.0, false}, {"wall_reflectivity", 0.0, 100.0, false},
};

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

void checkParams(const SceneSpec& spec, const std::vector<std::string>& allowed) {
  for (const auto& kv : spec.params) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == kv.first;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw std::invalid_argument("scene '" + spec.type + "' has no parameter '" + kv.first +
                                  "'; allowed: " + list);
    }
    for (const ParamBound& b : kParamBounds) {
      if (kv.first != b.name) continue;
      const double x = kv.second;
      if (!(x >= b.lo && x <= b.hi) || (b.whole && x != std::floor(x))) {
        throw std::invalid_argument("scene '" + spec.type + "': " + kv.first + " must be " +
                                    (b.whole ? "a whole number" : "a number") + " in [" +
                                    number(b.lo) + ", " + number(b.hi) + "], got " + number(x));
      }
    }
  }
}

}  // namespace rvio::scenes
