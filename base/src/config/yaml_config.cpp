#include "rvio/config/yaml_config.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include "rvio/core/file_read.h"

namespace rvio::config {

// Beyond YAML itself, a settings file has one document, each key once per map, no anchors or
// aliases, scalar keys only and at most kMaxYamlDepth levels of nesting (docs/fuzzing.md). A file
// is read bounded: a regular file within kSettingsFile's size (rvio/core/file_read.h).
namespace {
/// ConfigError::what() lists this many issues, then "... and N more problems" (issues() has all).
constexpr size_t kMaxIssuesShown = 20;
/// Maps and lists nest at most this deep in a settings file.
constexpr size_t kMaxYamlDepth = 64;
}  // namespace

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
  const size_t shown = std::min(issues.size(), kMaxIssuesShown);
  for (size_t i = 0; i < shown; ++i) {
    if (i) s << "\n";
    s << issues[i].str();
  }
  if (issues.size() > shown) {
    s << "\n... and " << issues.size() - shown << " more problem"
      << (issues.size() - shown == 1 ? "" : "s") << " in " << issues[0].file;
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

/// Raised inside the first pass to stop at a nesting too deep (before yaml-cpp's recursion).
struct TooDeep {
  YAML::Mark mark;
};

/// The first pass over the events of the text: what YAML allows and a settings file must not
/// have. Duplicate keys (yaml-cpp keeps the first silently), anchors and aliases (a few lines can
/// expand to gigabytes: "billion laughs"), keys that are not scalars, nesting deeper than
/// kMaxYamlDepth (yaml-cpp recurses once per level).
class StrictnessCheck : public YAML::EventHandler {
 public:
  explicit StrictnessCheck(Diagnostics& diag) : diag_(diag) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    node(mark, anchor, true, "");
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    node(mark, YAML::NullAnchor, false, "");
    anchorIssue(mark, "an alias (*name)");
  }
  void OnScalar(const YAML::Mark& mark,
                const std::string&,
                YAML::anchor_t anchor,
                const std::string& value) override {
    node(mark, anchor, true, value);
  }
  void OnSequenceStart(const YAML::Mark& mark,
                       const std::string&,
                       YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    node(mark, anchor, false, "");
    open(mark, false);
  }
  void OnSequenceEnd() override { open_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark,
                  const std::string&,
                  YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    node(mark, anchor, false, "");
    open(mark, true);
  }
  void OnMapEnd() override { open_.pop_back(); }

 private:
  struct Level {
    bool map = false;
    size_t nodes = 0;                      // map: keys and values alternate; list: the index
    std::map<std::string, int> key_lines;  // map: each key and the line it first appears on
    std::string key;                       // map: the current key
  };

  std::string path() const {
    std::string out;
    for (const Level& l : open_) {
      if (l.map) {
        out += (out.empty() ? "" : ".") + l.key;
      } else if (l.nodes > 0) {
        out += "[" + std::to_string(l.nodes - 1) + "]";
      }
    }
    return out;
  }

  void anchorIssue(const YAML::Mark& mark, const char* what) {
    diag_.addAt(mark.line + 1,
                mark.column + 1,
                path(),
                std::string("uses ") + what +
                    ": anchors (&name) and aliases (*name) are not allowed in a settings file "
                    "(write the values out)");
  }

  // Every node: as a map's key, checks it is a scalar and not there already.
  void node(const YAML::Mark& mark, YAML::anchor_t anchor, bool scalar, const std::string& value) {
    if (!open_.empty()) {
      Level& level = open_.back();
      const bool is_key = level.map && level.nodes % 2 == 0;
      ++level.nodes;
      if (is_key) {
        level.key = scalar ? value : "?";
        if (!scalar) {
          diag_.addAt(mark.line + 1,
                      mark.column + 1,
                      path(),
                      "a key must be a plain name, not a list or a map");
        } else if (!level.key_lines.emplace(value, mark.line + 1).second) {
          diag_.addAt(mark.line + 1,
                      mark.column + 1,
                      path(),
                      "appears twice in the same map (first on line " +
                          std::to_string(level.key_lines[value]) + "): give each key once");
        }
      }
    }
    if (anchor != YAML::NullAnchor) anchorIssue(mark, "an anchor (&name)");
  }

  void open(const YAML::Mark& mark, bool map) {
    if (open_.size() >= kMaxYamlDepth) throw TooDeep{mark};
    open_.push_back(Level{map, 0, {}, {}});
  }

  Diagnostics& diag_;
  std::vector<Level> open_;
};

/// yaml-cpp's message with a lower-case start, for "is not valid YAML: ...".
std::string yamlMessage(std::string msg) {
  if (!msg.empty()) msg[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(msg[0])));
  return msg;
}

void addParseError(Diagnostics& diag, const YAML::Mark& mark, const std::string& msg) {
  if (mark.line >= 0) {
    diag.addAt(mark.line + 1, mark.column + 1, "", "is not valid YAML: " + yamlMessage(msg));
  } else {
    diag.add("", "is not valid YAML: " + yamlMessage(msg));
  }
}

/// The strictness pass (one document, see StrictnessCheck); false if it found a problem.
bool checkStrict(const std::string& text, Diagnostics& diag) {
  const size_t before = diag.issues().size();
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    StrictnessCheck check(diag);
    if (parser.HandleNextDocument(check)) {
      struct SecondDocument : StrictnessCheck {
        using StrictnessCheck::StrictnessCheck;
        void OnDocumentStart(const YAML::Mark& mark) override {
          if (!seen) start = mark;
          seen = true;
        }
        bool seen = false;
        YAML::Mark start;
      };
      Diagnostics ignored(diag.file());
      SecondDocument second(ignored);
      if (parser.HandleNextDocument(second) && second.seen) {
        diag.addAt(second.start.line + 1,
                   second.start.column + 1,
                   "",
                   "a second YAML document starts here: a settings file holds one document "
                   "(remove the '---' line and what follows, or merge the two)");
      }
    }
  } catch (const TooDeep& e) {
    diag.addAt(e.mark.line + 1,
               e.mark.column + 1,
               "",
               "nests maps and lists deeper than " + std::to_string(kMaxYamlDepth) +
                   " levels, the most a settings file may have");
  } catch (const YAML::Exception& e) {
    addParseError(diag, e.mark, e.msg);
  }
  return diag.issues().size() == before;
}

YAML::Node parseChecked(const std::string& text, Diagnostics& diag) {
  if (!checkStrict(text, diag)) return YAML::Node();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    addParseError(diag, e.mark, e.msg);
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
  std::string text;
  try {
    text = readFile(path, kSettingsFile);
  } catch (const FileReadError& e) {
    diag.add("", e.problem());
    return YAML::Node();
  }
  return parseChecked(text, diag);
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
