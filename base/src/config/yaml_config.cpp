#include "rvio/config/yaml_config.h"

#include <cmath>
#include <fstream>
#include <limits>

namespace rvio::config {

std::string Issue::str() const {
  std::ostringstream s;
  s << file;
  if (line > 0) s << ":" << line << ":" << column;
  s << ": ";
  if (!key.empty()) s << "'" << key << "' ";
  s << message;
  return s.str();
}

namespace {
std::string joinIssues(const std::vector<Issue>& issues) {
  std::ostringstream s;
  for (size_t i = 0; i < issues.size(); ++i) {
    if (i) s << "\n";
    s << issues[i].str();
  }
  return s.str();
}
}  // namespace

ConfigError::ConfigError(std::vector<Issue> issues)
    : std::runtime_error(joinIssues(issues)), issues_(std::move(issues)) {}

void Diagnostics::add(const YAML::Node& at, const std::string& key, const std::string& message) {
  Issue issue{file_, 0, 0, key, message};
  if (at.IsDefined()) {
    const YAML::Mark mark = at.Mark();
    if (mark.line >= 0) {
      issue.line = mark.line + 1;
      issue.column = mark.column + 1;
    }
  }
  issues_.push_back(std::move(issue));
}

void Diagnostics::add(const std::string& key, const std::string& message) {
  issues_.push_back(Issue{file_, 0, 0, key, message});
}

void Diagnostics::addAt(int line, int column, const std::string& key, const std::string& message) {
  issues_.push_back(Issue{file_, line, column, key, message});
}

void Diagnostics::throwIfAny() const {
  if (!issues_.empty()) throw ConfigError(issues_);
}

namespace {
YAML::Node parseChecked(const std::string& text, Diagnostics& diag) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diag.addAt(e.mark.line + 1, e.mark.column + 1, "", "is not valid YAML: " + e.msg);
    return YAML::Node();
  }
  if (!root.IsDefined() || root.IsNull()) {
    diag.add("", "is empty: expected a YAML map of settings");
    return YAML::Node();
  }
  if (!root.IsMap()) {
    diag.add(root, "", "must be a YAML map of settings at the top level");
    return YAML::Node();
  }
  return root;
}
}  // namespace

YAML::Node loadYamlFile(const std::string& path, Diagnostics& diag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diag.add("", "cannot be opened (missing file or no permission)");
    return YAML::Node();
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseChecked(text.str(), diag);
}

YAML::Node parseYamlString(const std::string& text, Diagnostics& diag) {
  return parseChecked(text, diag);
}

// ---- checks ----

namespace {
std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

Check<double> positive() {
  return [](const double& x) { return x > 0.0 ? "" : std::string("a number > 0"); };
}
Check<double> nonNegative() {
  return [](const double& x) { return x >= 0.0 ? "" : std::string("a number >= 0"); };
}
Check<double> range(double lo, double hi) {
  return [lo, hi](const double& x) {
    return (x >= lo && x <= hi) ? "" : "a number in [" + num(lo) + ", " + num(hi) + "]";
  };
}
Check<double> openRange(double lo, double hi) {
  return [lo, hi](const double& x) {
    return (x > lo && x < hi) ? "" : "a number in (" + num(lo) + ", " + num(hi) + ")";
  };
}
Check<int> positiveInt() {
  return [](const int& x) { return x > 0 ? "" : std::string("an integer > 0"); };
}
Check<int> intRange(int lo, int hi) {
  return [lo, hi](const int& x) {
    return (x >= lo && x <= hi)
               ? ""
               : "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
}
Check<std::string> oneOf(std::vector<std::string> allowed) {
  return [allowed](const std::string& x) {
    for (const auto& a : allowed)
      if (a == x) return std::string();
    std::string list;
    for (size_t i = 0; i < allowed.size(); ++i) list += (i ? ", " : "") + allowed[i];
    return "one of {" + list + "}";
  };
}

// ---- conversions ----

template <>
std::string typeName<double>() { return "a number"; }
template <>
std::string typeName<int>() { return "an integer"; }
template <>
std::string typeName<int64_t>() { return "an integer"; }
template <>
std::string typeName<uint64_t>() { return "a non-negative integer"; }
template <>
std::string typeName<bool>() { return "true or false"; }
template <>
std::string typeName<std::string>() { return "a string"; }
template <>
std::string typeName<Eigen::Vector3d>() { return "a list of 3 numbers [x, y, z]"; }
template <>
std::string typeName<Eigen::Vector4d>() { return "a list of 4 numbers"; }
template <>
std::string typeName<std::vector<double>>() { return "a list of numbers"; }
template <>
std::string typeName<std::vector<std::string>>() { return "a list of strings"; }

namespace {
bool scalarToDouble(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return std::isfinite(out);
}
}  // namespace

template <>
bool convertNode<double>(const YAML::Node& n, double& out) { return scalarToDouble(n, out); }

template <>
bool convertNode<int64_t>(const YAML::Node& n, int64_t& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<int64_t>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return true;
}
template <>
bool convertNode<int>(const YAML::Node& n, int& out) {
  int64_t v = 0;
  if (!convertNode<int64_t>(n, v)) return false;
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) return false;
  out = static_cast<int>(v);
  return true;
}
template <>
bool convertNode<uint64_t>(const YAML::Node& n, uint64_t& out) {
  if (!n.IsScalar() || (!n.Scalar().empty() && n.Scalar()[0] == '-')) return false;
  try {
    out = n.as<uint64_t>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return true;
}
template <>
bool convertNode<bool>(const YAML::Node& n, bool& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<bool>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return true;
}
template <>
bool convertNode<std::string>(const YAML::Node& n, std::string& out) {
  if (!n.IsScalar()) return false;
  out = n.Scalar();
  return true;
}
template <>
bool convertNode<std::vector<double>>(const YAML::Node& n, std::vector<double>& out) {
  if (!n.IsSequence()) return false;
  out.clear();
  for (const auto& e : n) {
    double x = 0;
    if (!scalarToDouble(e, x)) return false;
    out.push_back(x);
  }
  return true;
}
template <>
bool convertNode<std::vector<std::string>>(const YAML::Node& n, std::vector<std::string>& out) {
  if (!n.IsSequence()) return false;
  out.clear();
  for (const auto& e : n) {
    if (!e.IsScalar()) return false;
    out.push_back(e.Scalar());
  }
  return true;
}
template <>
bool convertNode<Eigen::Vector3d>(const YAML::Node& n, Eigen::Vector3d& out) {
  std::vector<double> v;
  if (!convertNode(n, v) || v.size() != 3) return false;
  out = Eigen::Vector3d(v[0], v[1], v[2]);
  return true;
}
template <>
bool convertNode<Eigen::Vector4d>(const YAML::Node& n, Eigen::Vector4d& out) {
  std::vector<double> v;
  if (!convertNode(n, v) || v.size() != 4) return false;
  out = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
  return true;
}

// ---- MapReader ----

MapReader::MapReader(const YAML::Node& node, std::string path, Diagnostics& diag)
    : node_(node), path_(std::move(path)), diag_(&diag) {
  is_map_ = node_.IsDefined() && node_.IsMap();
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    diag_->add(node_, path_.empty() ? "(top level)" : path_, "must be a map of settings");
  }
}

bool MapReader::has(const std::string& key) const { return is_map_ && node_[key].IsDefined(); }

YAML::Node MapReader::raw(const std::string& key) {
  known_.insert(key);
  if (!is_map_) return YAML::Node();
  return node_[key];
}

void MapReader::fail(const std::string& key, const std::string& message) {
  if (is_map_ && node_[key].IsDefined()) {
    diag_->add(node_[key], keyPath(key), message);
  } else if (node_.IsDefined()) {
    diag_->add(node_, keyPath(key), message);
  } else {
    diag_->add(keyPath(key), message);
  }
}

MapReader MapReader::map(const std::string& key, bool required) {
  known_.insert(key);
  if (!is_map_ || !node_[key].IsDefined()) {
    if (required) fail(key, "is required (expected a map of settings)");
    return MapReader(YAML::Node(), keyPath(key), *diag_);
  }
  return MapReader(node_[key], keyPath(key), *diag_);
}

std::vector<MapReader> MapReader::sequenceOfMaps(const std::string& key, bool required) {
  known_.insert(key);
  std::vector<MapReader> out;
  if (!is_map_ || !node_[key].IsDefined()) {
    if (required) fail(key, "is required (expected a list of maps)");
    return out;
  }
  const YAML::Node seq = node_[key];
  if (!seq.IsSequence()) {
    diag_->add(seq, keyPath(key), "expected a list of maps");
    return out;
  }
  for (size_t i = 0; i < seq.size(); ++i) {
    out.emplace_back(seq[i], keyPath(key) + "[" + std::to_string(i) + "]", *diag_);
  }
  return out;
}

void MapReader::finish() {
  if (!is_map_) return;
  std::string allowed;
  for (const auto& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
  for (const auto& kv : node_) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    if (!known_.count(k)) {
      diag_->add(kv.first, keyPath(k), "is not a known key; allowed here: " + allowed);
    }
  }
}

}  // namespace rvio::config
