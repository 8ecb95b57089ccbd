#include "rvio/sim/harness/expected_outcome.h"

#include <algorithm>
#include <cstdio>

#include "rvio/sim/pipeline/configuration_run.h"

namespace rvio::sim {

void readExpectedOutcome(config::MapReader& section, ExpectedOutcome& out) {
  if (!section.present() || !section.node().IsMap()) return;  // a non-map is already reported
  section.optional("drift_variant", out.drift_variant,
                   config::oneOf({"final", "return_to_start"}));
  for (const auto& kv : section.node()) {
    const std::string name = kv.first.as<std::string>();
    if (name == "drift_variant") continue;
    ConfigurationExpectation e;
    config::MapReader c = section.map(name);
    const auto& known = knownConfigurationNames();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string allowed;
      for (const auto& k : known) allowed += (allowed.empty() ? "" : ", ") + k;
      section.fail(name, "is not a configuration (allowed: " + allowed + ")");
      continue;
    }
    c.required("status", e.status, config::oneOf({"ok", "failed", "any"}));
    double x = 0;
    const auto bound = [&](const char* key, std::optional<double>& slot) {
      if (c.optional(key, x, config::positive())) slot = x;
      if (slot && e.status != "ok") c.fail(key, "is a bound on a working estimate: needs status ok");
    };
    bound("ape_max_m", e.ape_max_m);
    bound("rpe10_max_m", e.rpe10_max_m);
    bound("drift_max_cm_per_m", e.drift_max_cm_per_m);
    bound("return_to_start_max_cm_per_m", e.return_to_start_max_cm_per_m);
    c.finish();
    out.configurations[name] = e;
  }
  section.finish();
}

ExpectedOutcome loadExpectedOutcome(const std::string& path) {
  config::Diagnostics diag(path);
  const YAML::Node root = config::loadYamlFile(path, diag);
  ExpectedOutcome out;
  if (diag.ok() && root.IsMap()) {
    config::MapReader top(root, "", diag);
    config::MapReader section = top.map("expected");
    readExpectedOutcome(section, out);
  }
  diag.throwIfAny();
  return out;
}

std::vector<std::string> checkExpectedOutcome(const ExpectedOutcome& expected,
                                              const eval::RunMetrics& metrics) {
  std::vector<std::string> problems;
  for (const auto& [name, e] : expected.configurations) {
    const eval::ConfigurationMetrics* m = metrics.find(name);
    if (!m) {
      problems.push_back(name + ": expected " + e.status + " but it was not run");
      continue;
    }
    if (e.status == "any") continue;
    if (e.status == "failed") {
      if (!m->failed) problems.push_back(name + ": expected to fail, but it worked");
      continue;
    }
    if (m->failed) {
      problems.push_back(name + ": expected to work, but it failed: " + m->failure_reason);
      continue;
    }
    const auto check = [&](const char* what, const std::optional<double>& value,
                           const std::optional<double>& bound, const char* unit) {
      if (!bound) return;
      char buf[160];
      if (!value) {
        std::snprintf(buf, sizeof buf, "%s: %s cannot be computed (bound %.3f %s)", name.c_str(),
                      what, *bound, unit);
        problems.push_back(buf);
      } else if (*value > *bound) {
        std::snprintf(buf, sizeof buf, "%s: %s %.3f %s > %.3f %s", name.c_str(), what, *value, unit,
                      *bound, unit);
        problems.push_back(buf);
      }
    };
    check("APE", m->ape_m, e.ape_max_m, "m");
    check("RPE10", m->rpe10_m, e.rpe10_max_m, "m");
    check("drift", m->drift_cm_per_m, e.drift_max_cm_per_m, "cm/m");
    check("return-to-start drift", m->return_to_start_cm_per_m, e.return_to_start_max_cm_per_m,
          "cm/m");
  }
  return problems;
}

}  // namespace rvio::sim
