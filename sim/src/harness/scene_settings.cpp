// The `scene` section: a generated scene {type, seed, params} or an MJCF file {file, extent_m}.
//
// A scene file is an MJCF document whose <asset> and <worldbody> children are taken as they are,
// under the scenes contract (static geoms in the worldbody, reflectivity in user="...").
#include <filesystem>

#include "rvio/core/file_read.h"
#include "scenario_sections.h"

namespace rvio::sim {

namespace {
// The text between <tag ...> and </tag>; false if the element is absent.
bool innerText(const std::string& xml, const std::string& tag, std::string& out) {
  const size_t open = xml.find("<" + tag);
  if (open == std::string::npos) return false;
  const size_t start = xml.find('>', open);
  const size_t end = xml.find("</" + tag + ">", start);
  if (start == std::string::npos || end == std::string::npos) return false;
  out = xml.substr(start + 1, end - start - 1);
  return true;
}

// Bounded (rvio/core/file_read.h): a directory or a device such as /dev/zero is named, not read.
std::string readSceneFile(const std::string& path, std::string* problem) {
  try {
    return readFile(path, kSettingsFile);
  } catch (const FileReadError& e) {
    *problem = "scene file '" + path + "' " + e.problem();
    return "";
  }
}
}  // namespace

scenes::SceneXml makeScene(const SceneSettings& scene) {
  if (scene.file.empty()) return scenes::generateScene(scene.spec);
  std::string problem;
  const std::string text = readSceneFile(scene.file, &problem);
  if (!problem.empty()) throw std::invalid_argument(problem);
  scenes::SceneXml xml;
  if (!innerText(text, "worldbody", xml.worldbody)) {
    throw std::invalid_argument("scene file '" + scene.file + "' has no <worldbody>...</worldbody>");
  }
  innerText(text, "asset", xml.assets);
  xml.extent_m = scenes::param(scene.spec, "extent_m", 50.0);
  xml.description = "scene file " + std::filesystem::path(scene.file).filename().string();
  return xml;
}

void readSceneSettings(config::MapReader& r, SceneSettings& s, const std::string& base_dir) {
  const size_t issues_before = r.diagnostics().issues().size();
  const bool has_type = r.has("type"), has_file = r.has("file");
  if (has_type && has_file) r.fail("file", "cannot be given together with 'type'");
  if (!has_type && !has_file && r.present()) r.fail("type", "is required (or give 'file')");
  r.optional("type", s.spec.type, config::oneOf(scenes::sceneTypes()));
  std::string file;
  if (r.optional("file", file)) {
    const std::filesystem::path p(file);
    s.file = (p.is_absolute() ? p : std::filesystem::path(base_dir) / p).lexically_normal().string();
    s.spec.type.clear();
    if (!std::filesystem::exists(s.file)) {
      r.fail("file", "cannot be opened: no file '" + s.file + "' (relative paths start at the "
                     "scenario's folder)");
    }
  }
  uint64_t seed = s.spec.seed;
  if (r.optional("seed", seed)) s.spec.seed = seed;
  const YAML::Node params = r.raw("params");
  if (params.IsDefined()) {
    if (!params.IsMap()) {
      r.diagnostics().add(params, r.path() + ".params", "expected a map of numbers {name: value}");
    } else {
      s.spec.params.clear();
      for (const auto& kv : params) {
        const std::string name = kv.first.Scalar();
        double v = 0;
        if (!config::convertNode(kv.second, v)) {
          r.diagnostics().add(kv.second, r.path() + ".params." + name, "expected a number");
        } else {
          s.spec.params[name] = v;
        }
      }
    }
  }
  double extent = 0;
  if (r.optional("extent_m", extent, config::positive())) s.spec.params["extent_m"] = extent;
  r.finish();
  // build it once: a generator's own checks (unknown parameter, range) become issues here
  if (r.present() && r.diagnostics().issues().size() == issues_before) {
    try {
      makeScene(s);
    } catch (const std::exception& e) {
      r.fail(s.file.empty() ? "params" : "file", e.what());
    }
  }
}

void writeSceneSettings(YAML::Emitter& out, const SceneSettings& s) {
  if (!s.file.empty()) {
    out << YAML::Key << "file" << YAML::Value << s.file;
    const auto it = s.spec.params.find("extent_m");
    if (it != s.spec.params.end()) out << YAML::Key << "extent_m" << YAML::Value << it->second;
    return;
  }
  out << YAML::Key << "type" << YAML::Value << s.spec.type;
  out << YAML::Key << "seed" << YAML::Value << s.spec.seed;
  out << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
  for (const auto& kv : s.spec.params) out << YAML::Key << kv.first << YAML::Value << kv.second;
  out << YAML::EndMap;
}

}  // namespace rvio::sim
