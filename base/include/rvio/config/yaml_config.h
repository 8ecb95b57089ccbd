// Validated reading of YAML configuration files (scenarios, sensor and estimator settings).
//
// Every problem of a file is collected, not just the first: an unknown key, a wrong type, a value
// out of range, a missing required key. Each issue names the file, the line and column (as yaml-cpp
// reports them, 1-based here), the dotted key path and what is allowed. After reading, call
// Diagnostics::throwIfAny() to turn the issues into one ConfigError.
//
//   Diagnostics diag("scenarios/forest1.yaml");
//   YAML::Node root = loadYamlFile("scenarios/forest1.yaml", diag);   // file / parse errors
//   MapReader r(root, "", diag);
//   r.required("name", name);
//   r.optional("rate_hz", rate, positive());
//   MapReader cam = r.map("camera");          // nested map; missing -> empty reader, no issue
//   cam.optional("fov_deg", fov, openRange(0.0, 180.0));
//   cam.finish();  r.finish();                 // unknown keys, listing the allowed ones
//   diag.throwIfAny();
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rvio::config {

/// One problem found in a configuration file.
struct Issue {
  std::string file;
  int line = 0;    ///< 1-based; 0 if unknown
  int column = 0;  ///< 1-based; 0 if unknown
  std::string key;  ///< dotted path, e.g. "radar.v_max_mps"
  std::string message;

  std::string str() const;
};

/// All problems of one or more files, as one exception.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Issue> issues);
  const std::vector<Issue>& issues() const { return issues_; }

 private:
  std::vector<Issue> issues_;
};

/// Collects the issues of one file.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  void add(const YAML::Node& at, const std::string& key, const std::string& message);
  void add(const std::string& key, const std::string& message);  ///< no position known
  void addAt(int line, int column, const std::string& key, const std::string& message);
  bool ok() const { return issues_.empty(); }
  const std::vector<Issue>& issues() const { return issues_; }
  const std::string& file() const { return file_; }
  /// Throws ConfigError with every collected issue, if there is any.
  void throwIfAny() const;

 private:
  std::string file_;
  std::vector<Issue> issues_;
};

/// Loads a YAML file. A missing file, a parse error or an empty document is reported to `diag`
/// and returns a null node.
YAML::Node loadYamlFile(const std::string& path, Diagnostics& diag);
/// Parses YAML text (for tests and embedded defaults), reporting like loadYamlFile.
YAML::Node parseYamlString(const std::string& text, Diagnostics& diag);

/// A value check: returns "" when the value is allowed, else a description of what is allowed.
template <class T>
using Check = std::function<std::string(const T&)>;

Check<double> positive();
Check<double> nonNegative();
Check<double> range(double lo, double hi);      ///< lo <= x <= hi
Check<double> openRange(double lo, double hi);  ///< lo < x < hi
Check<int> positiveInt();
Check<int> intRange(int lo, int hi);
Check<std::string> oneOf(std::vector<std::string> allowed);

/// Reads the keys of one YAML map, recording which keys were used.
class MapReader {
 public:
  /// `node` may be null (an absent optional section): every optional() keeps its default.
  MapReader(const YAML::Node& node, std::string path, Diagnostics& diag);

  template <class T>
  bool required(const std::string& key, T& out, const Check<T>& check = {}) {
    return read(key, out, check, true);
  }
  template <class T>
  bool optional(const std::string& key, T& out, const Check<T>& check = {}) {
    return read(key, out, check, false);
  }

  /// A nested map. Absent and not required: an empty reader (defaults stay). Not a map: an issue.
  MapReader map(const std::string& key, bool required = false);
  /// A nested sequence of maps, e.g. waypoints. Not a sequence: an issue and an empty result.
  std::vector<MapReader> sequenceOfMaps(const std::string& key, bool required = false);
  /// Raw node of a key (marks it used); null when absent.
  YAML::Node raw(const std::string& key);

  bool has(const std::string& key) const;
  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  Diagnostics& diagnostics() { return *diag_; }
  /// Reports an issue on this map's key `key` (e.g. for checks across keys).
  void fail(const std::string& key, const std::string& message);

  /// Reports every key that no read touched, listing the allowed (read) keys.
  void finish();

 private:
  std::string keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  template <class T>
  bool read(const std::string& key, T& out, const Check<T>& check, bool required);

  YAML::Node node_;
  std::string path_;
  Diagnostics* diag_;
  std::set<std::string> known_;
  bool is_map_ = false;
};

/// Name of a type for messages ("a number", "an integer", ...).
template <class T>
std::string typeName();

/// Converts a scalar/sequence node to T; returns false (no throw) on a type mismatch.
template <class T>
bool convertNode(const YAML::Node& node, T& out);

template <class T>
bool MapReader::read(const std::string& key, T& out, const Check<T>& check, bool required) {
  known_.insert(key);
  if (!is_map_) {
    if (required) fail(key, "is required");
    return false;
  }
  const YAML::Node value = node_[key];
  if (!value.IsDefined()) {
    if (required) fail(key, "is required (expected " + typeName<T>() + ")");
    return false;
  }
  T parsed{};
  if (!convertNode(value, parsed)) {
    std::ostringstream got;
    if (value.IsScalar()) {
      got << "'" << value.Scalar() << "'";
    } else if (value.IsSequence()) {
      got << "a sequence";
    } else if (value.IsMap()) {
      got << "a map";
    } else {
      got << "nothing";
    }
    diag_->add(value, keyPath(key), "expected " + typeName<T>() + ", got " + got.str());
    return false;
  }
  if (check) {
    const std::string problem = check(parsed);
    if (!problem.empty()) {
      std::ostringstream msg;
      msg << "must be " << problem;
      if (value.IsScalar()) msg << ", got " << value.Scalar();
      diag_->add(value, keyPath(key), msg.str());
      return false;
    }
  }
  out = parsed;
  return true;
}

}  // namespace rvio::config
