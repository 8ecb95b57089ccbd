#include "rvio/eval/run_metrics.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rvio/eval/ape.h"
#include "rvio/eval/atomic_file.h"
#include "rvio/eval/drift.h"
#include "rvio/eval/rpe.h"

namespace rvio::eval {

const ConfigurationMetrics* RunMetrics::find(const std::string& name) const {
  for (const ConfigurationMetrics& c : configurations) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

namespace {

void fail(ConfigurationMetrics& m, const std::string& reason) {
  if (m.failed) return;  // keep the first reason
  m.failed = true;
  m.failure_reason = reason;
}

bool increasing(const Trajectory& t) {
  for (size_t i = 1; i < t.size(); ++i) {
    if (t[i].t_ns <= t[i - 1].t_ns) return false;
  }
  return true;
}

std::optional<double> rmseOf(const std::optional<ErrorStats>& s) {
  if (!s) return std::nullopt;
  return s->rmse;
}

}  // namespace

ConfigurationMetrics evaluateConfiguration(const std::string& name,
                                           const Trajectory& reference,
                                           const Trajectory& estimate,
                                           const EvaluationOptions& options,
                                           bool estimator_reported_divergence) {
  if (reference.empty()) throw std::invalid_argument("evaluate: the ground truth has no pose");
  if (!increasing(reference)) {
    throw std::invalid_argument("evaluate: ground-truth stamps must increase strictly");
  }
  if (const auto bad = findNonFinitePose(reference)) {
    throw std::invalid_argument("evaluate: ground truth has a " + *bad);
  }
  ConfigurationMetrics m;
  m.name = name;
  if (estimator_reported_divergence) fail(m, "the estimator reported itself diverged");
  if (estimate.empty()) {
    fail(m, "no estimated pose");
    return m;
  }
  if (!increasing(estimate)) {
    fail(m, "estimate stamps do not increase strictly");
    return m;
  }
  if (const auto bad = findNonFinitePose(estimate)) {
    fail(m, *bad);
    return m;
  }
  // throws std::invalid_argument for a stamp that has no ground truth (association.h): a data or
  // harness error, not an estimator failure
  const Association a = associate(reference, estimate, options.association);

  const Trajectory aligned = alignOrigin(a.reference, a.estimate);
  m.ape = computeStats(apeTranslationErrors(a.reference, aligned));

  RpeOptions rpe;
  rpe.delta_m = options.rpe_delta_m;
  rpe.delta_tolerance = options.rpe_delta_tolerance;
  m.rpe10 = computeStats(rpeTranslation(a.reference, aligned, rpe).errors);
  rpe.pairing = RpePairing::kAllPairs;  // pairs from the estimate too, as evo's --all_pairs
  m.rpe10_all_pairs = computeStats(rpeTranslation(a.reference, aligned, rpe).errors);
  m.ape_m = rmseOf(m.ape);
  m.rpe10_m = rmseOf(m.rpe10);
  m.rpe10_all_pairs_m = rmseOf(m.rpe10_all_pairs);

  const double length = options.path_length_m.value_or(pathLength(reference));
  if (length > 0.0) {
    m.drift_cm_per_m = finalDriftCmPerM(a.reference, aligned, length);
    m.return_to_start_cm_per_m = returnToStartCmPerM(a.estimate, length);
  }
  const double span_s = nsToSeconds(reference.back().t_ns - reference.front().t_ns);
  if (const auto why = divergenceReason(a.reference, aligned, span_s, length, options.bounds)) {
    fail(m, *why);
  }
  return m;
}

// ---- JSON ----

namespace {

using Json = nlohmann::ordered_json;

Json orNull(const std::optional<double>& x) { return x ? Json(*x) : Json(); }

Json statsJson(const std::optional<ErrorStats>& s) {
  if (!s) return Json();
  Json j = Json::object();
  j["rmse"] = s->rmse;
  j["mean"] = s->mean;
  j["median"] = s->median;
  j["std"] = s->std;
  j["min"] = s->min;
  j["max"] = s->max;
  j["sse"] = s->sse;
  j["count"] = static_cast<uint64_t>(s->count);
  return j;
}

// Typed field access with errors that name the file and the dotted key.
class Reader {
 public:
  Reader(const Json& obj, std::string file, std::string prefix = "")
      : obj_(obj), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!obj.is_object()) error("", "must be an object, got " + jsonTypeName(obj));
  }

  [[noreturn]] void error(const std::string& key, const std::string& what) const {
    std::string dotted = prefix_;
    if (!key.empty()) dotted += (dotted.empty() ? "" : ".") + key;
    throw JsonError(file_ + ": " + (dotted.empty() ? "document" : "'" + dotted + "'") + " " + what);
  }

  Reader child(const Json& obj, const std::string& key) const {
    return Reader(obj, file_, prefix_.empty() ? key : prefix_ + "." + key);
  }

  const Json* get(const std::string& key) const {
    const auto it = obj_.find(key);
    return it == obj_.end() ? nullptr : &*it;
  }

  std::optional<double> number(const std::string& key) const {
    const Json* v = get(key);
    if (!v || v->is_null()) return std::nullopt;
    if (!v->is_number()) error(key, "must be a number or null, got " + jsonTypeName(*v));
    return v->get<double>();
  }

  /// A key every metrics.json has: absent is an error (a silently missing value would be scored
  /// as "cannot be computed"); an explicit null is nullopt.
  std::optional<double> requiredNumber(const std::string& key) const {
    if (!get(key)) error(key, "is required (null when it cannot be computed)");
    return number(key);
  }

  std::string string(const std::string& key, bool required) const {
    const Json* v = get(key);
    if (!v || v->is_null()) {
      if (required) error(key, "is required");
      return "";
    }
    if (!v->is_string()) error(key, "must be a string, got " + jsonTypeName(*v));
    return v->get<std::string>();
  }

  std::optional<ErrorStats> stats(const std::string& key) const {
    const Json* v = get(key);
    if (!v || v->is_null()) return std::nullopt;
    const Reader r = child(*v, key);
    ErrorStats s;
    const auto need = [&](const char* k) {
      const auto x = r.number(k);
      if (!x) r.error(k, "is required");
      return *x;
    };
    s.rmse = need("rmse");
    s.mean = need("mean");
    s.median = need("median");
    s.std = need("std");
    s.min = need("min");
    s.max = need("max");
    s.sse = need("sse");
    s.count = static_cast<size_t>(r.count("count", need("count")));
    return s;
  }

  /// A whole number >= 0 (files written before counts were integers have "1e+05" for 100000).
  int64_t count(const std::string& key, double x) const {
    if (!(x >= 0 && x <= 9e18 && x == std::floor(x))) error(key, "must be a whole number >= 0");
    return static_cast<int64_t>(x);
  }

  /// An optional object of whole non-negative numbers ({"imu_duplicate": 3, ...}).
  std::map<std::string, int64_t> counts(const std::string& key) const {
    std::map<std::string, int64_t> out;
    const Json* v = get(key);
    if (!v || v->is_null()) return out;
    const Reader r = child(*v, key);
    for (const auto& [name, value] : v->items()) {
      const auto x = r.number(name);
      if (!x) r.error(name, "must be a whole number >= 0");
      out[name] = r.count(name, *x);
    }
    return out;
  }

  const Json& configurations() const {
    const Json* v = get("configurations");
    if (!v) error("configurations", "is required");
    if (!v->is_object()) error("configurations", "must be an object, got " + jsonTypeName(*v));
    return *v;
  }

 private:
  const Json& obj_;
  std::string file_, prefix_;
};

Json countsJson(const std::map<std::string, int64_t>& counts) {
  Json j = Json::object();
  for (const auto& [name, n] : counts) j[name] = n;
  return j;
}

}  // namespace

Json toJson(const RunMetrics& metrics) {
  Json j = Json::object();
  j["scenario"] = metrics.scenario;
  j["length_m"] = orNull(metrics.length_m);
  j["duration_s"] = orNull(metrics.duration_s);
  j["real_time_factor"] = orNull(metrics.real_time_factor);
  j["drift_variant"] = metrics.drift_variant;
  Json configs = Json::object();
  for (const ConfigurationMetrics& c : metrics.configurations) {
    Json cj = Json::object();
    cj["status"] = c.failed ? "failed" : "ok";
    if (c.failed) cj["reason"] = c.failure_reason;
    cj["ape_m"] = orNull(c.ape_m);
    cj["rpe10_m"] = orNull(c.rpe10_m);
    cj["rpe10_all_pairs_m"] = orNull(c.rpe10_all_pairs_m);
    cj["drift_cm_per_m"] = orNull(c.drift_cm_per_m);
    cj["return_to_start_cm_per_m"] = orNull(c.return_to_start_cm_per_m);
    cj["ms_per_image"] = orNull(c.ms_per_image);
    cj["ms_per_radar_scan"] = orNull(c.ms_per_radar_scan);
    cj["ape"] = statsJson(c.ape);
    cj["rpe10"] = statsJson(c.rpe10);
    cj["rpe10_all_pairs"] = statsJson(c.rpe10_all_pairs);
    if (!c.rejected.empty()) cj["rejected"] = countsJson(c.rejected);
    configs[c.name] = std::move(cj);
  }
  j["configurations"] = std::move(configs);
  if (!metrics.faults.empty()) j["faults"] = countsJson(metrics.faults);
  return j;
}

RunMetrics runMetricsFromJson(const Json& json, const std::string& source) {
  const Reader r(json, source);
  RunMetrics m;
  m.scenario = r.string("scenario", true);
  m.length_m = r.requiredNumber("length_m");
  m.duration_s = r.requiredNumber("duration_s");
  m.real_time_factor = r.requiredNumber("real_time_factor");
  m.drift_variant = r.string("drift_variant", false);
  if (m.drift_variant.empty()) m.drift_variant = "final";
  if (m.drift_variant != "final" && m.drift_variant != "return_to_start") {
    r.error("drift_variant",
            "must be \"final\" or \"return_to_start\", got \"" + m.drift_variant + "\"");
  }
  for (const auto& [name, cj] : r.configurations().items()) {
    const Reader c = r.child(cj, "configurations." + name);
    ConfigurationMetrics cm;
    cm.name = name;
    const std::string status = c.string("status", true);
    if (status != "ok" && status != "failed") {
      c.error("status", "must be \"ok\" or \"failed\", got \"" + status + "\"");
    }
    cm.failed = status == "failed";
    cm.failure_reason = c.string("reason", false);
    cm.ape_m = c.requiredNumber("ape_m");
    cm.rpe10_m = c.requiredNumber("rpe10_m");
    cm.rpe10_all_pairs_m = c.requiredNumber("rpe10_all_pairs_m");
    cm.drift_cm_per_m = c.requiredNumber("drift_cm_per_m");
    cm.return_to_start_cm_per_m = c.requiredNumber("return_to_start_cm_per_m");
    cm.ms_per_image = c.requiredNumber("ms_per_image");
    cm.ms_per_radar_scan = c.requiredNumber("ms_per_radar_scan");
    cm.ape = c.stats("ape");
    cm.rpe10 = c.stats("rpe10");
    cm.rpe10_all_pairs = c.stats("rpe10_all_pairs");
    cm.rejected = c.counts("rejected");
    m.configurations.push_back(cm);
  }
  m.faults = r.counts("faults");
  return m;
}

void writeRunMetrics(const std::string& path, const RunMetrics& metrics) {
  writeFileAtomically(path, dumpJson(toJson(metrics)) + "\n");  // a merge never reads half of it
}

RunMetrics readRunMetrics(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  return runMetricsFromJson(parseJson(text.str(), path), path);
}

}  // namespace rvio::eval
