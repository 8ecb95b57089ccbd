#include <map>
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
  }
}

}  // namespace rvio::scenes
