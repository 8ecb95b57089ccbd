// Sweep variants: the base scenario's YAML with one key path set, validated by the loader.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "rvio/config/yaml_config.h"
#include "rvio/sim/harness/run_jobs.h"
#include "rvio/sim/harness/scenario.h"
#include "rvio/sim/harness/sweep.h"

namespace rvio::sim {

namespace {

namespace fs = std::filesystem;

// --param, --set and each value: far longer than any key path or number (the whole command
// line is checked before anything is parsed)
constexpr size_t kMaxSweepTextLength = 256;

bool isKeyCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

std::string shortened(const std::string& text) {
  return text.size() <= 40 ? text : text.substr(0, 40) + "... (" + std::to_string(text.size()) +
                                        " characters)";
}

std::vector<std::string> splitList(const std::string& list, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(list);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!list.empty() && list.back() == sep) out.push_back("");
  return out;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

std::string keysOf(const YAML::Node& map) {
  std::string out;
  for (const auto& kv : map) out += (out.empty() ? "" : ", ") + kv.first.as<std::string>();
  return out;
}

/// Sets `path` (dotted) in `root` to the scalar `value`; a problem is appended if it cannot be.
void setPath(YAML::Node root, const std::string& path, const std::string& value,
             std::vector<std::string>& problems) {
  if (path.size() > kMaxSweepTextLength || value.size() > kMaxSweepTextLength) {
    problems.push_back("'" + shortened(path) + "=" + shortened(value) + "': a key path or value "
                       "has at most " + std::to_string(kMaxSweepTextLength) + " characters");
    return;
  }
  const std::vector<std::string> keys = splitList(path, '.');
  for (const std::string& k : keys) {
    if (k.empty() || !std::all_of(k.begin(), k.end(), isKeyCharacter)) {
      problems.push_back("'" + path + "' is not a dotted key path (e.g. trajectory.speed_mps)");
      return;
    }
  }
  YAML::Node node = root;
  std::string prefix;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    prefix += (prefix.empty() ? "" : ".") + keys[i];
    YAML::Node next = node[keys[i]];
    if (!next.IsDefined() || next.IsNull()) {
      node[keys[i]] = YAML::Node(YAML::NodeType::Map);  // a missing section: created
      next.reset(node[keys[i]]);
    } else if (!next.IsMap()) {
      problems.push_back("'" + prefix + "' is " +
                         (next.IsScalar() ? "the value '" + next.Scalar() + "'" : "a list") +
                         ", not a section, so '" + path + "' cannot be set");
      return;
    }
    node.reset(next);  // rebind (operator= would assign into the tree)
  }
  const YAML::Node leaf = node[keys.back()];
  if (leaf.IsDefined() && leaf.IsMap()) {
    problems.push_back("'" + path + "' is a section; a sweep sets one value, e.g. one of its keys: " +
                       keysOf(leaf));
    return;
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    problems.push_back("value '" + value + "' for '" + path + "' is not YAML: " + e.msg);
    return;
  }
  if (value.empty() || !parsed.IsScalar()) {
    problems.push_back("value '" + value + "' for '" + path + "' must be a single value (a number, "
                       "a word), not a list or a map");
    return;
  }
  node[keys.back()] = parsed;
}

void addOnce(std::vector<std::string>& lines, const std::string& line) {
  if (std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
}

// The value as part of a run name: every character but letters, digits, '_', '.', '-' becomes '_'.
std::string sanitized(std::string value) {
  for (char& c : value) {
    if (!isKeyCharacter(c) && c != '.' && c != '-') c = '_';
  }
  return value;
}

}  // namespace

std::vector<std::string> splitSweepValues(const std::string& list) {
  const std::vector<std::string> values = splitList(list, ',');
  if (values.empty()) throw SweepError("--values: no values given (e.g. --values 2,4,6)");
  std::set<std::string> seen;
  for (const std::string& v : values) {
    if (v.empty()) throw SweepError("--values: an empty value in '" + shortened(list) + "'");
    if (v.size() > kMaxSweepTextLength) {
      throw SweepError("--values: the value '" + shortened(v) + "' is longer than " +
                       std::to_string(kMaxSweepTextLength) + " characters");
    }
    if (!seen.insert(v).second) throw SweepError("--values: '" + v + "' is given twice");
  }
  return values;
}

std::vector<std::pair<std::string, std::string>> splitSweepSettings(const std::string& list) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& item : splitList(list, ',')) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw SweepError("--set: expected key.path=value, got '" + item + "'");
    }
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return out;
}

std::string sweepName(const SweepSpec& spec) {
  if (!spec.name.empty()) return spec.name;
  const std::string last = spec.parameter.substr(spec.parameter.rfind('.') + 1);
  return scenarioNameOf(spec.base_file) + "_" + last;
}

std::vector<SweepVariant> makeSweepVariants(const SweepSpec& spec) {
  loadScenario(spec.base_file);  // the base must be valid itself (config::ConfigError if not)
  if (spec.values.empty()) throw SweepError("no values to sweep");
  if (spec.parameter.empty()) throw SweepError("no parameter to sweep (e.g. trajectory.speed_mps)");
  const std::string base_dir = fs::absolute(fs::path(spec.base_file)).parent_path().string();
  const std::string name = sweepName(spec);
  std::vector<std::string> problems;
  std::vector<SweepVariant> variants;
  std::set<std::string> names;
  for (const std::string& value : spec.values) {
    YAML::Node root = YAML::LoadFile(spec.base_file);
    std::vector<std::string> mine;
    for (const auto& [path, fixed] : spec.fixed) setPath(root, path, fixed, mine);
    setPath(root, spec.parameter, value, mine);
    if (!mine.empty()) {  // a path problem is the same for every value: reported once
      for (const std::string& m : mine) addOnce(problems, m);
      continue;
    }
    SweepVariant v;
    v.value = value;
    v.name = name + "_" + sanitized(value);
    if (!names.insert(v.name).second) {
      problems.push_back("value '" + value + "' gives the same run name as another: " + v.name);
      continue;
    }
    root["name"] = v.name;
    if (spec.duration_s) root["duration_s"] = *spec.duration_s;
    root.remove("expected");
    YAML::Node scene = root["scene"];
    if (scene.IsMap() && scene["file"] && scene["file"].IsScalar() &&
        fs::path(scene["file"].Scalar()).is_relative()) {  // the variant lives elsewhere
      scene["file"] = (fs::path(base_dir) / scene["file"].Scalar()).lexically_normal().string();
    }
    YAML::Emitter out;
    out.SetDoublePrecision(15);
    out << root;
    v.yaml = "# " + spec.parameter + " = " + value + " (radvio sweep of " + spec.base_file +
             ")\n" + out.c_str() + "\n";
    try {
      parseScenario(v.yaml, spec.base_file + " [" + spec.parameter + "=" + value + "]", base_dir);
    } catch (const config::ConfigError& e) {
      for (const config::Issue& issue : e.issues()) {
        const std::string what = (issue.key.empty() ? "" : "'" + issue.key + "' ") + issue.message;
        // an unknown key is wrong for every value: say it once, without the value
        addOnce(problems, what.find("is not a known key") != std::string::npos
                              ? what
                              : spec.parameter + "=" + value + ": " + what);
      }
      continue;
    }
    variants.push_back(std::move(v));
  }
  if (!problems.empty()) throw SweepError(joinLines(problems));
  return variants;
}

}  // namespace rvio::sim
