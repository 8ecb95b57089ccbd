#include "rvio/sim/harness/expected_outcome.h"

#include <algorithm>
#include <cstdio>
#include <iterator>

#include "rvio/eval/statistics.h"
#include "rvio/sim/pipeline/configuration_run.h"

namespace rvio::sim {

namespace {

struct MetricKey {
  const char* prefix;  // in the scenario file: ape_mean_max_m
  const char* unit;
  const char* metric;  // eval::campaignMetrics()
  const char* title;   // in messages
};

const std::vector<MetricKey>& metricKeys() {
  static const std::vector<MetricKey> keys = {{"ape", "m", "ape_m", "APE"},
                                              {"rpe10", "m", "rpe10_m", "RPE10"},
                                              {"drift", "cm/m", "drift_cm_per_m", "drift"},
                                              {"return_to_start", "cm/m", "return_to_start_cm_per_m",
                                               "return-to-start drift"}};
  return keys;
}

const std::vector<std::string>& statistics() {
  static const std::vector<std::string> names = {"mean", "median", "p90", "p95"};
  return names;
}

std::string keyUnit(const MetricKey& m) { return std::string(m.unit) == "m" ? "m" : "cm_per_m"; }

// The campaign keys of one configuration's expectation.
void readCampaignBounds(config::MapReader& c, ConfigurationExpectation& e) {
  double x = 0;
  if (c.optional("failure_rate_min", x, config::range(0, 1))) e.failure_rate_min = x;
  if (c.optional("failure_rate_max", x, config::range(0, 1))) e.failure_rate_max = x;
  for (const MetricKey& m : metricKeys()) {
    for (const std::string& statistic : statistics()) {
      const std::string key = std::string(m.prefix) + "_" + statistic + "_max_" + keyUnit(m);
      if (c.optional(key, x, config::positive())) {
        e.statistic_bounds.push_back({key, m.metric, statistic, x});
      }
    }
  }
}

// Refuses the combinations no campaign can meet.
void checkCampaignBounds(config::MapReader& c, const ConfigurationExpectation& e) {
  if (e.failure_rate_min && e.failure_rate_max && *e.failure_rate_min > *e.failure_rate_max) {
    c.fail("failure_rate_min", "is above failure_rate_max");
  }
  if (e.status == "ok" && e.failure_rate_min && *e.failure_rate_min > 0) {
    c.fail("failure_rate_min", "contradicts status ok (every run must work): use status any");
  }
  if (e.status == "failed" && e.failure_rate_max && *e.failure_rate_max < 1) {
    c.fail("failure_rate_max", "contradicts status failed (every run must fail): use status any");
  }
  for (const StatisticBound& b : e.statistic_bounds) {
    if (e.status == "failed") {
      c.fail(b.key, "is a bound on working runs: contradicts status failed");
    } else if (e.failure_rate_min && *e.failure_rate_min >= 1) {
      c.fail(b.key, "is a bound on working runs, but failure_rate_min 1 leaves none");
    }
  }
}

}  // namespace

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
    readCampaignBounds(c, e);
    const auto statuses = config::oneOf({"ok", "failed", "any"});
    if (e.hasCampaignBounds()) {
      c.optional("status", e.status, statuses);
    } else {
      c.required("status", e.status, statuses);
    }
    double x = 0;
    const auto bound = [&](const char* key, std::optional<double>& slot) {
      if (c.optional(key, x, config::positive())) slot = x;
      if (slot && e.status != "ok") c.fail(key, "is a bound on a working estimate: needs status ok");
    };
    bound("ape_max_m", e.ape_max_m);
    bound("rpe10_max_m", e.rpe10_max_m);
    bound("drift_max_cm_per_m", e.drift_max_cm_per_m);
    bound("return_to_start_max_cm_per_m", e.return_to_start_max_cm_per_m);
    checkCampaignBounds(c, e);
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

namespace {

std::string format(const char* fmt, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// The value of a statistic over the sample (mean, median, pNN).
double statisticOf(const std::string& statistic, const std::vector<double>& values) {
  if (statistic == "mean") {
    double sum = 0;
    for (const double v : values) sum += v;
    return sum / static_cast<double>(values.size());
  }
  if (statistic == "median") return eval::quantile(values, 0.5);
  return eval::quantile(values, std::stod(statistic.substr(1)) / 100.0);  // p90, p95
}

// One run's metrics from the campaign's rows of that run (missing configurations left out).
eval::RunMetrics runOf(const std::vector<const eval::CampaignRow*>& rows) {
  eval::RunMetrics m;
  m.scenario = rows.front()->scenario;
  m.drift_variant = rows.front()->drift_variant;
  for (const eval::CampaignRow* r : rows) {
    if (r->status == "missing") continue;
    eval::ConfigurationMetrics c;
    c.name = r->configuration;
    c.failed = r->status == "failed";
    c.failure_reason = r->reason;
    c.ape_m = r->ape_m;
    c.rpe10_m = r->rpe10_m;
    c.drift_cm_per_m = r->drift_cm_per_m;
    c.return_to_start_cm_per_m = r->return_to_start_cm_per_m;
    m.configurations.push_back(c);
  }
  return m;
}

// The campaign keys of one configuration over one scenario × variant.
void checkDistribution(const std::string& who,  // "forest1: radvio"
                       const std::string& name,
                       const ConfigurationExpectation& e,
                       const eval::CampaignCell& cell,
                       const std::vector<const eval::CampaignRow*>& rows,
                       std::vector<std::string>& problems) {
  const std::string counts =
      std::to_string(cell.failed) + "/" + std::to_string(cell.completed) + " = ";
  if (e.failure_rate_min || e.failure_rate_max) {
    const auto rate = cell.failureRate();
    if (!rate) {
      problems.push_back(who + ": failure rate cannot be computed (no run completed)");
    } else if (e.failure_rate_min && *rate < *e.failure_rate_min) {
      problems.push_back(who + ": failure rate " + counts +
                         format("%.2f < %.2f", *rate, *e.failure_rate_min));
    } else if (e.failure_rate_max && *rate > *e.failure_rate_max) {
      problems.push_back(who + ": failure rate " + counts +
                         format("%.2f > %.2f", *rate, *e.failure_rate_max));
    }
  }
  for (const StatisticBound& b : e.statistic_bounds) {
    std::vector<double> values;
    for (const eval::CampaignRow* r : rows) {
      if (r->configuration != name || r->status != "ok") continue;
      if (const auto v = eval::campaignMetric(*r, b.metric)) values.push_back(*v);
    }
    const auto m = std::find_if(metricKeys().begin(), metricKeys().end(),
                                [&](const MetricKey& k) { return b.metric == k.metric; });
    const std::string what = std::string(m->title) + " " + b.statistic;
    if (values.empty()) {
      problems.push_back(who + ": " + what + " cannot be computed (no working run with a value)");
      continue;
    }
    const double x = statisticOf(b.statistic, values);
    if (x > b.max) {
      problems.push_back(who + ": " + what + " " +
                         format((std::string("%.3f ") + m->unit + " > %.3f " + m->unit).c_str(), x,
                                b.max) +
                         " over " + std::to_string(values.size()) + " runs");
    }
  }
}

}  // namespace

std::vector<std::string> checkCampaignExpectations(
    const eval::CampaignResults& results,
    const std::map<std::string, ExpectedOutcome>& expected_by_scenario) {
  std::vector<std::string> problems;
  std::vector<std::pair<std::string, std::string>> groups;  // scenario, variant: table order
  for (const eval::CampaignCell& c : results.cells) {
    if (std::find(groups.begin(), groups.end(), std::make_pair(c.scenario, c.variant)) ==
        groups.end()) {
      groups.emplace_back(c.scenario, c.variant);
    }
  }
  for (const auto& [scenario, variant] : groups) {
    const auto expected = expected_by_scenario.find(scenario);
    if (expected == expected_by_scenario.end()) continue;
    const std::string where = variant.empty() ? scenario : scenario + " (" + variant + ")";
    std::map<int, std::vector<const eval::CampaignRow*>> by_run;
    std::vector<const eval::CampaignRow*> rows;
    for (const eval::CampaignRow& r : results.rows) {
      if (r.scenario != scenario || r.variant != variant) continue;
      by_run[r.index].push_back(&r);
      rows.push_back(&r);
    }
    for (const auto& [name, e] : expected->second.configurations) {
      const eval::CampaignCell* cell = results.find(scenario, variant, name);
      if (!cell) {
        problems.push_back(where + ": " + name + ": expected " + e.status +
                           " but it is not in the campaign");
        continue;
      }
      if (cell->missing > 0) {
        problems.push_back(where + ": " + name + ": " + std::to_string(cell->missing) + " of " +
                           std::to_string(cell->missing + cell->completed) + " runs missing");
      }
      checkDistribution(where + ": " + name, name, e, *cell, rows, problems);
    }
    // the single-run keys, on every run
    ExpectedOutcome per_run = expected->second;
    for (auto it = per_run.configurations.begin(); it != per_run.configurations.end();) {
      const eval::CampaignCell* cell = results.find(scenario, variant, it->first);
      it = cell ? std::next(it) : per_run.configurations.erase(it);  // reported above
    }
    for (const auto& [index, run_rows] : by_run) {
      ExpectedOutcome present = per_run;
      for (const eval::CampaignRow* r : run_rows) {
        if (r->status == "missing") present.configurations.erase(r->configuration);  // counted above
      }
      for (const std::string& p : checkExpectedOutcome(present, runOf(run_rows))) {
        const size_t colon = p.find(": ");
        problems.push_back(where + ": " + p.substr(0, colon) + ": seed " +
                           std::to_string(run_rows.front()->seed) + " (run " +
                           std::to_string(index) + "): " + p.substr(colon + 2));
      }
    }
  }
  return problems;
}

}  // namespace rvio::sim
