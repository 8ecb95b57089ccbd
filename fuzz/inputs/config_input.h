// One input of the `yaml_config` fuzz target, also fed by the unit test FuzzRegressions.YamlConfig:
// rvio::config on any text (the strictness pass, yaml-cpp, every typed read of MapReader over the
// whole document). Returns normally for an accepted or refused file (ConfigError); anything else
// escapes, and is a finding.
#pragma once

#include <string>
#include <vector>

#include "rvio/config/yaml_config.h"

namespace rvio::fuzz {

namespace detail {
// Reads every key of the map as every type the readers ask for, then its nested maps and lists.
inline void walk(config::MapReader& r, int depth) {
  if (!r.node().IsMap()) return;
  for (const auto& kv : r.node()) {
    if (!kv.first.IsScalar()) continue;
    const std::string key = kv.first.Scalar();
    double d = 0;
    int i = 0;
    int64_t l = 0;
    uint64_t u = 0;
    bool b = false;
    std::string s;
    std::vector<double> v;
    std::vector<std::string> vs;
    Eigen::Vector3d v3;
    Eigen::Vector4d v4;
    r.optional(key, d, config::range(-1e3, 1e3));
    r.optional(key, i, config::intRange(0, 100));
    r.optional(key, l);
    r.optional(key, u);
    r.optional(key, b);
    r.optional(key, s, config::oneOf({"a", "b"}));
    r.optional(key, v);
    r.optional(key, vs);
    r.optional(key, v3);
    r.optional(key, v4);
    if (depth < 8 && kv.second.IsMap()) {
      config::MapReader inner = r.map(key);
      walk(inner, depth + 1);
      inner.finish();
    } else if (depth < 8 && kv.second.IsSequence()) {
      for (config::MapReader& item : r.sequenceOfMaps(key)) {
        walk(item, depth + 1);
        item.finish();
      }
    }
  }
  int missing = 0;
  r.required("a_required_key", missing);
}
}  // namespace detail

inline void yamlConfigInput(const std::string& text) {
  config::Diagnostics diag("fuzz.yaml");
  const YAML::Node root = config::parseYamlString(text, diag);
  if (diag.ok()) {
    config::MapReader r(root, "", diag);
    detail::walk(r, 0);
    r.finish();
  }
  try {
    diag.throwIfAny();
  } catch (const config::ConfigError& e) {
    (void)e.what();
  }
}

}  // namespace rvio::fuzz
