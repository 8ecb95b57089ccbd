#include "rvio/eval/campaign_results.h"
#include "rvio/eval/run_folder.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "rvio/eval/atomic_file.h"
#include "rvio/eval/json_io.h"
#include "rvio/eval/results_table.h"
#include "rvio/eval/run_metrics.h"
#include "table_text.h"

namespace rvio::eval {

const std::vector<std::string>& campaignMetrics() {
  static const std::vector<std::string> keys = {"ape_m", "rpe10_m", "drift_cm_per_m",
                                                "return_to_start_cm_per_m"};
  return keys;
}

std::optional<double> campaignMetric(const CampaignRow& row, const std::string& key) {
  if (key == "ape_m") return row.ape_m;
  if (key == "rpe10_m") return row.rpe10_m;
  if (key == "drift_cm_per_m") return row.drift_cm_per_m;
  if (key == "return_to_start_cm_per_m") return row.return_to_start_cm_per_m;
  throw std::invalid_argument("campaignMetric: unknown metric '" + key + "'");
}

std::optional<double> CampaignCell::failureRate() const {
  if (completed == 0) return std::nullopt;
  return static_cast<double>(failed) / static_cast<double>(completed);
}

const SampleSummary* CampaignCell::metric(const std::string& key) const {
  const auto it = metrics.find(key);
  return it == metrics.end() ? nullptr : &it->second;
}

const CampaignCell* CampaignResults::find(const std::string& scenario,
                                          const std::string& variant,
                                          const std::string& configuration) const {
  for (const CampaignCell& c : cells) {
    if (c.scenario == scenario && c.variant == variant && c.configuration == configuration) {
      return &c;
    }
  }
  return nullptr;
}

// ---- merge ----

namespace {

// The configurations in the paper's column order, then any other in first-seen order.
std::vector<std::string> orderedConfigurations(const std::vector<std::string>& seen) {
  std::vector<std::string> out;
  for (const auto& [key, title] : paperConfigurations()) {
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) out.push_back(key);
  }
  for (const std::string& name : seen) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

// The scenarios in the results table's row order (inPaperOrder): the paper's ten first, then the
// others in first-seen order.
std::vector<std::string> scenarioOrder(const std::vector<std::string>& first_seen) {
  std::vector<RunMetrics> runs;
  for (const std::string& name : first_seen) {
    RunMetrics r;
    r.scenario = name;
    runs.push_back(r);
  }
  std::vector<std::string> names;
  for (const RunMetrics& r : inPaperOrder(runs)) names.push_back(r.scenario);
  return names;
}

CampaignRow rowOf(const CampaignRun& run, const std::string& configuration) {
  CampaignRow row;
  row.index = run.index;
  row.scenario = run.scenario;
  row.variant = run.variant;
  row.seed = run.seed;
  row.configuration = configuration;
  row.run_dir = run.run_dir;
  return row;
}

using GroupKey = std::pair<std::string, std::string>;  // scenario, variant

// The average NEES of each cell over its ok runs that have a <config>_nees.csv.
std::vector<CampaignNees> campaignNees(const CampaignResults& results) {
  std::vector<CampaignNees> out;
  for (const CampaignCell& cell : results.cells) {
    std::vector<std::vector<NeesRecord>> runs;
    for (const CampaignRow& r : results.rows) {
      if (r.scenario != cell.scenario || r.variant != cell.variant ||
          r.configuration != cell.configuration || r.status != "ok") {
        continue;
      }
      const std::filesystem::path file =
          std::filesystem::path(r.run_dir) / (r.configuration + "_nees.csv");
      if (std::filesystem::exists(file)) runs.push_back(readNeesCsv(file.string()));
    }
    if (runs.empty()) continue;
    out.push_back({cell.scenario, cell.variant, cell.configuration, static_cast<int>(runs.size()),
                   averageNees(runs)});
  }
  return out;
}

}  // namespace

CampaignResults mergeCampaign(const std::vector<CampaignRun>& runs,
                              const std::string& reference_configuration) {
  // read every run that has a metrics.json; the others are missing
  std::vector<std::optional<RunMetrics>> metrics;
  std::vector<std::string> missing_reason;  // of each run without metrics
  std::vector<std::string> seen;
  for (const CampaignRun& run : runs) {
    const std::filesystem::path dir(run.run_dir);
    const std::filesystem::path file = dir / "metrics.json";
    // a run folder of ours says in its manifest whether its run finished (docs/run-folders.md)
    if (std::filesystem::exists(dir / kManifestFile) && !isCompleteOutputFolder(run.run_dir)) {
      metrics.emplace_back();
      missing_reason.push_back("incomplete: " + run.run_dir + "/" + kManifestFile +
                               " does not say the run finished");
      continue;
    }
    if (!std::filesystem::exists(file)) {
      metrics.emplace_back();
      missing_reason.push_back("no metrics.json in " + run.run_dir);
      continue;
    }
    missing_reason.emplace_back();
    metrics.push_back(readRunMetrics(file.string()));
    for (const ConfigurationMetrics& c : metrics.back()->configurations) {
      if (std::find(seen.begin(), seen.end(), c.name) == seen.end()) seen.push_back(c.name);
    }
  }
  if (seen.empty()) {
    for (const auto& [key, title] : paperConfigurations()) seen.push_back(key);
  }
  const std::vector<std::string> configurations = orderedConfigurations(seen);

  std::vector<CampaignRow> rows;
  for (size_t i = 0; i < runs.size(); ++i) {
    for (const std::string& name : configurations) {
      CampaignRow row = rowOf(runs[i], name);
      const ConfigurationMetrics* m = metrics[i] ? metrics[i]->find(name) : nullptr;
      if (!metrics[i]) {
        row.status = "missing";
        row.reason = missing_reason[i];
      } else if (!m) {
        row.status = "missing";
        row.reason = "not in " + runs[i].run_dir + "/metrics.json";
      } else {
        row.status = m->failed ? "failed" : "ok";
        row.reason = m->failure_reason;
        row.ape_m = m->ape_m;
        row.rpe10_m = m->rpe10_m;
        row.drift_cm_per_m = m->drift_cm_per_m;
        row.return_to_start_cm_per_m = m->return_to_start_cm_per_m;
        row.drift_variant = metrics[i]->drift_variant;
      }
      rows.push_back(std::move(row));
    }
  }
  CampaignResults results = campaignFromRows(std::move(rows), reference_configuration);
  results.nees = campaignNees(results);
  return results;
}

CampaignResults campaignFromRows(std::vector<CampaignRow> rows,
                                 const std::string& reference_configuration) {
  CampaignResults out;
  out.reference_configuration = reference_configuration;
  std::vector<std::string> seen;
  std::vector<GroupKey> groups;  // first-seen order
  for (const CampaignRow& r : rows) {
    if (r.status != "ok" && r.status != "failed" && r.status != "missing") {
      throw std::invalid_argument("campaign row " + std::to_string(r.index) + " (" +
                                  r.configuration + "): status must be ok, failed or missing, got '" +
                                  r.status + "'");
    }
    if (std::find(seen.begin(), seen.end(), r.configuration) == seen.end()) {
      seen.push_back(r.configuration);
    }
    const GroupKey g{r.scenario, r.variant};
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  out.configurations = orderedConfigurations(seen);
  const auto configRank = [&](const std::string& name) {
    return std::find(out.configurations.begin(), out.configurations.end(), name) -
           out.configurations.begin();
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const CampaignRow& a, const CampaignRow& b) {
    return std::make_tuple(a.index, configRank(a.configuration)) <
           std::make_tuple(b.index, configRank(b.configuration));
  });
  std::vector<std::string> scenarios;
  for (const GroupKey& g : groups) {
    if (std::find(scenarios.begin(), scenarios.end(), g.first) == scenarios.end()) {
      scenarios.push_back(g.first);
    }
  }
  scenarios = scenarioOrder(scenarios);
  const auto scenarioRank = [&](const std::string& name) {
    return std::find(scenarios.begin(), scenarios.end(), name) - scenarios.begin();
  };
  std::stable_sort(groups.begin(), groups.end(), [&](const GroupKey& a, const GroupKey& b) {
    return scenarioRank(a.first) < scenarioRank(b.first);
  });
  out.rows = std::move(rows);

  for (const auto& [scenario, variant] : groups) {
    // per configuration: the rows of this scenario × variant
    std::map<std::string, std::vector<const CampaignRow*>> by_config;
    for (const CampaignRow& r : out.rows) {
      if (r.scenario == scenario && r.variant == variant) by_config[r.configuration].push_back(&r);
    }
    for (const std::string& name : out.configurations) {
      const auto it = by_config.find(name);
      if (it == by_config.end()) continue;
      CampaignCell cell;
      cell.scenario = scenario;
      cell.variant = variant;
      cell.configuration = name;
      bool drift_variant_set = false;
      std::map<std::string, std::vector<double>> values;
      for (const CampaignRow* r : it->second) {
        if (r->status == "missing") {
          ++cell.missing;
          continue;
        }
        ++cell.completed;
        if (!drift_variant_set) {
          cell.drift_variant = r->drift_variant;
          drift_variant_set = true;
        }
        if (r->status == "failed") {
          ++cell.failed;
          ++cell.reasons[r->reason];
          continue;
        }
        for (const std::string& key : campaignMetrics()) {
          if (const auto v = campaignMetric(*r, key)) values[key].push_back(*v);
        }
      }
      for (const auto& [key, sample] : values) {
        if (const auto s = summarize(sample)) cell.metrics[key] = *s;
      }
      out.cells.push_back(std::move(cell));
    }

    // paired comparisons: the reference against each other configuration on the same runs
    const auto ref = by_config.find(reference_configuration);
    if (ref == by_config.end()) continue;
    std::map<int, const CampaignRow*> ref_by_run;
    for (const CampaignRow* r : ref->second) ref_by_run[r->index] = r;
    for (const std::string& name : out.configurations) {
      if (name == reference_configuration || !by_config.count(name)) continue;
      for (const std::string& key : campaignMetrics()) {
        CampaignComparison c;
        c.scenario = scenario;
        c.variant = variant;
        c.reference = reference_configuration;
        c.other = name;
        c.metric = key;
        std::vector<double> a, b;
        for (const CampaignRow* o : by_config[name]) {
          const auto r = ref_by_run.find(o->index);
          if (r == ref_by_run.end()) continue;
          const CampaignRow& q = *r->second;
          if (q.status == "ok" && o->status == "failed") ++c.only_reference_ok;
          if (q.status == "failed" && o->status == "ok") ++c.only_other_ok;
          if (q.status != "ok" || o->status != "ok") continue;
          const auto x = campaignMetric(q, key), y = campaignMetric(*o, key);
          if (!x || !y) continue;
          a.push_back(*x);
          b.push_back(*y);
        }
        if (const auto d = pairedDifference(a, b)) c.difference = *d;
        out.comparisons.push_back(std::move(c));
      }
    }
  }
  return out;
}

// ---- files ----

namespace {

using namespace table_text;

using Json = nlohmann::ordered_json;

// The shortest text that reads back as the same double (what campaign.csv holds).
std::string exact(const std::optional<double>& x) {
  if (!x) return "";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, *x);
  return std::string(buf, r.ptr);
}

std::string titleOf(const std::string& configuration) {
  for (const auto& [key, title] : paperConfigurations()) {
    if (key == configuration) return title;
  }
  return configuration;
}

std::string groupName(const std::string& scenario, const std::string& variant) {
  return variant.empty() ? scenario : scenario + " (" + variant + ")";
}

Json orNull(const std::optional<double>& x) { return x ? Json(*x) : Json(); }

Json summaryJson(const SampleSummary& s) {
  Json j = Json::object();
  j["n"] = static_cast<uint64_t>(s.n);
  j["mean"] = s.mean;
  j["std"] = orNull(s.std);
  j["median"] = s.median;
  j["min"] = s.min;
  j["max"] = s.max;
  j["ci95_low"] = orNull(s.ci_low);
  j["ci95_high"] = orNull(s.ci_high);
  return j;
}

// A metric column group of the markdown table: the drift group shows each scenario's variant.
struct MetricGroup {
  std::string title, unit;
  std::string key;  // "" for drift: by the cell's drift variant
  int decimals;
};

const std::vector<MetricGroup>& metricGroups() {
  static const std::vector<MetricGroup> groups = {
      {"APE", "m", "ape_m", 3}, {"RPE", "m", "rpe10_m", 3}, {"Drift", "cm/m", "", 2}};
  return groups;
}

std::string keyOf(const MetricGroup& g, const std::string& drift_variant) {
  if (!g.key.empty()) return g.key;
  return drift_variant == "return_to_start" ? "return_to_start_cm_per_m" : "drift_cm_per_m";
}

std::string failureCount(const CampaignCell& c) {
  std::string s = std::to_string(c.failed) + "/" + std::to_string(c.completed);
  if (c.missing > 0) s += " (" + std::to_string(c.missing) + " missing)";
  return s;
}

// The cells of one metric group in one row: "mean ± std", failures as "k/N ×"; the lowest mean
// bold when its CI lies entirely below the CI of the next lowest mean.
std::vector<std::string> groupCells(const CampaignResults& results,
                                    const std::string& scenario,
                                    const std::string& variant,
                                    const MetricGroup& g) {
  std::vector<std::string> text;
  std::vector<const SampleSummary*> shown;
  for (const std::string& name : results.configurations) {
    const CampaignCell* c = results.find(scenario, variant, name);
    const SampleSummary* s = c ? c->metric(keyOf(g, c->drift_variant)) : nullptr;
    shown.push_back(s);
    std::string cell;
    if (s) {
      cell = fixed(s->mean, g.decimals);
      if (s->std) cell += " ± " + fixed(*s->std, g.decimals);
    } else if (c && c->completed > 0 && c->failed == c->completed) {
      cell = "×";
    } else {
      cell = "−";
    }
    if (c && c->failed > 0) {
      cell += " (" + std::to_string(c->failed) + "/" + std::to_string(c->completed) + " ×)";
    }
    text.push_back(cell);
  }
  // the best and the next best by mean
  int best = -1, next = -1;
  for (int i = 0; i < static_cast<int>(shown.size()); ++i) {
    if (!shown[i]) continue;
    if (best < 0 || shown[i]->mean < shown[best]->mean) {
      next = best;
      best = i;
    } else if (next < 0 || shown[i]->mean < shown[next]->mean) {
      next = i;
    }
  }
  if (best >= 0 && next >= 0 && shown[best]->ci_high && shown[next]->ci_low &&
      *shown[best]->ci_high < *shown[next]->ci_low) {
    text[best] = "**" + text[best] + "**";
  }
  return text;
}

std::string ciText(const SampleSummary& s, int decimals) {
  std::string t = fixed(s.mean, decimals);
  if (s.ci_low && s.ci_high) {
    t += " [" + fixed(*s.ci_low, decimals) + ", " + fixed(*s.ci_high, decimals) + "]";
  }
  return t + " n=" + std::to_string(s.n);
}

std::string comparisonText(const CampaignComparison& c, int decimals) {
  const PairedDifference& d = c.difference;
  if (d.n == 0) return "−";
  std::string t = fixed(d.mean, decimals);
  if (d.ci_low && d.ci_high) {
    t += " [" + fixed(*d.ci_low, decimals) + ", " + fixed(*d.ci_high, decimals) + "]";
  }
  return t + ", wins " + fixed(d.win_rate * static_cast<double>(d.n), d.ties % 2 ? 1 : 0) + "/" +
         std::to_string(d.n);
}

std::vector<GroupKey> groupsOf(const CampaignResults& results) {
  std::vector<GroupKey> groups;
  for (const CampaignCell& c : results.cells) {
    const GroupKey g{c.scenario, c.variant};
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  return groups;
}

std::string markdownOf(const CampaignResults& results) {
  const std::vector<GroupKey> groups = groupsOf(results);
  const size_t n_configs = results.configurations.size();
  std::ostringstream md;
  const auto driftVariantOf = [&](const GroupKey& g) {
    for (const CampaignCell& c : results.cells) {
      if (c.scenario == g.first && c.variant == g.second && c.completed > 0) return c.drift_variant;
    }
    return std::string("final");
  };
  const auto runsOf = [&](const GroupKey& g) {
    std::set<int> all, done;
    for (const CampaignRow& r : results.rows) {
      if (r.scenario != g.first || r.variant != g.second) continue;
      all.insert(r.index);
      if (r.status != "missing") done.insert(r.index);
    }
    return std::to_string(done.size()) + (done.size() == all.size()
                                              ? std::string()
                                              : " of " + std::to_string(all.size()));
  };

  // the paper's table
  std::vector<std::string> head = {"Sequence", "Runs"};
  for (const MetricGroup& g : metricGroups()) {
    for (const std::string& name : results.configurations) head.push_back(g.title + " " + titleOf(name));
  }
  md << "# Campaign results\n\n"
     << "Mean ± standard deviation (n − 1) over the runs (seeds) whose configuration did not fail. "
        "APE [m] after alignment by the first pose · RPE [m] over 10 m (RMSE) · final position "
        "drift [cm/m]; † return-to-start drift (the paper's fog protocol). (k/N ×): k of the N "
        "completed runs failed; × all failed; − no value. Bold: the lowest mean of the row's "
        "group whose 95 % confidence interval lies entirely below that of the next lowest mean.\n\n"
     << markdownRow(head) << markdownRule(1, head.size() - 1);
  for (const GroupKey& g : groups) {
    std::string name = groupName(g.first, g.second);
    if (driftVariantOf(g) == "return_to_start") name += " †";
    std::vector<std::string> row = {name, runsOf(g)};
    for (const MetricGroup& mg : metricGroups()) {
      for (std::string& cell : groupCells(results, g.first, g.second, mg)) row.push_back(cell);
    }
    md << markdownRow(row);
  }

  // failure rates
  std::vector<std::string> fhead = {"Sequence"};
  for (const std::string& name : results.configurations) fhead.push_back(titleOf(name));
  md << "\n## Failure rates (k/N)\n\n" << markdownRow(fhead) << markdownRule(1, n_configs);
  for (const GroupKey& g : groups) {
    std::vector<std::string> row = {groupName(g.first, g.second)};
    for (const std::string& name : results.configurations) {
      const CampaignCell* c = results.find(g.first, g.second, name);
      row.push_back(c ? failureCount(*c) : "−");
    }
    md << markdownRow(row);
  }

  // the confidence intervals
  md << "\n## 95 % confidence intervals of the mean (Student t)\n\n"
     << "mean [low, high] n=runs, over the runs that did not fail.\n";
  for (const MetricGroup& mg : metricGroups()) {
    md << "\n### " << (mg.key.empty() ? "Drift (final; † return to start)" : mg.title) << " ["
       << mg.unit << "]\n\n"
       << markdownRow(fhead) << markdownRule(1, n_configs);
    for (const GroupKey& g : groups) {
      std::vector<std::string> row = {groupName(g.first, g.second)};
      for (const std::string& name : results.configurations) {
        const CampaignCell* c = results.find(g.first, g.second, name);
        const SampleSummary* s = c ? c->metric(keyOf(mg, c->drift_variant)) : nullptr;
        row.push_back(s ? ciText(*s, mg.decimals) : "−");
      }
      md << markdownRow(row);
    }
  }

  // paired comparisons
  const bool any_comparison = !results.comparisons.empty();
  if (any_comparison) {
    const std::string ref = results.reference_configuration;
    md << "\n## Paired comparisons: " << titleOf(ref) << " minus each other configuration\n\n"
       << "Per run (the same seed and sensor stream), " << ref
       << "'s value minus the other's, over the runs where both worked: mean difference [95 % CI] "
          "(negative: "
       << ref << " is better), and wins of " << ref
       << " (lower value; a tie counts half).\n\n";
    std::vector<std::string> chead = {"Sequence", "Other"};
    for (const MetricGroup& mg : metricGroups()) chead.push_back(mg.title + " [" + mg.unit + "]");
    chead.push_back("Only " + titleOf(ref) + " worked");
    chead.push_back("Only the other worked");
    md << markdownRow(chead) << markdownRule(2, metricGroups().size() + 2);
    for (const GroupKey& g : groups) {
      for (const std::string& other : results.configurations) {
        if (other == ref) continue;
        std::vector<std::string> row = {groupName(g.first, g.second), titleOf(other)};
        const CampaignComparison* any = nullptr;
        for (const MetricGroup& mg : metricGroups()) {
          const std::string key = keyOf(mg, driftVariantOf(g));
          std::string cell = "−";
          for (const CampaignComparison& c : results.comparisons) {
            if (c.scenario == g.first && c.variant == g.second && c.other == other &&
                c.metric == key) {
              cell = comparisonText(c, mg.decimals);
              any = &c;
            }
          }
          row.push_back(cell);
        }
        if (!any) continue;
        row.push_back(std::to_string(any->only_reference_ok));
        row.push_back(std::to_string(any->only_other_ok));
        md << markdownRow(row);
      }
    }
  }

  // consistency
  if (!results.nees.empty()) {
    md << "\n## Consistency: average NEES over the runs that did not fail\n\n"
       << "Each run's NEES of position, attitude and velocity from the estimator's own covariance "
          "(3 expected for each, χ²(3)), averaged over the runs per 0.5 s; the mean of that "
          "average over the flight, and the share of the time it lies inside the two-sided 95 % "
          "band χ²(3N)/N of N runs. Below the band: the covariance is too large "
          "(underconfident); above: too small (overconfident).\n\n"
       << markdownRow({"Sequence", "Configuration", "Runs", "Position", "Attitude", "Velocity",
                       "Position in band", "Attitude in band", "Velocity in band"})
       << markdownRule(2, 7);
    for (const CampaignNees& n : results.nees) {
      double pos = 0, att = 0, vel = 0;
      int in_pos = 0, in_att = 0, in_vel = 0;
      for (const AverageNees& a : n.over_time) {
        pos += a.pos;
        att += a.att;
        vel += a.vel;
        in_pos += a.pos >= a.lower && a.pos <= a.upper;
        in_att += a.att >= a.lower && a.att <= a.upper;
        in_vel += a.vel >= a.lower && a.vel <= a.upper;
      }
      const double bins = static_cast<double>(std::max<size_t>(1, n.over_time.size()));
      const auto share = [&](int k) { return fixed(100.0 * k / bins, 0) + " %"; };
      md << markdownRow({groupName(n.scenario, n.variant), titleOf(n.configuration),
                         std::to_string(n.runs), fixed(pos / bins, 2), fixed(att / bins, 2),
                         fixed(vel / bins, 2), share(in_pos), share(in_att), share(in_vel)});
    }
  }

  // failure reasons
  std::ostringstream failures;
  for (const CampaignCell& c : results.cells) {
    for (const auto& [reason, count] : c.reasons) {
      failures << "- " << groupName(c.scenario, c.variant) << " / " << c.configuration << ": "
               << count << "× " << reason << "\n";
    }
  }
  if (!failures.str().empty()) md << "\n## Failures\n\n" << failures.str();
  // missing: a whole run once, else per configuration
  std::ostringstream missing;
  for (size_t i = 0; i < results.rows.size();) {
    size_t end = i;
    bool all_missing = true;
    while (end < results.rows.size() && results.rows[end].index == results.rows[i].index) {
      all_missing = all_missing && results.rows[end].status == "missing";
      ++end;
    }
    for (size_t k = i; k < end; ++k) {
      const CampaignRow& r = results.rows[k];
      if (r.status != "missing") continue;
      missing << "- run " << r.index << " (" << groupName(r.scenario, r.variant) << ", seed "
              << r.seed << ")" << (all_missing ? "" : " / " + r.configuration) << ": " << r.reason
              << "\n";
      if (all_missing) break;
    }
    i = end;
  }
  if (!missing.str().empty()) md << "\n## Missing\n\n" << missing.str();
  return md.str();
}

std::string csvOf(const CampaignResults& results) {
  std::ostringstream csv;
  csv << "index,scenario,variant,seed,configuration,status,ape_m,rpe10_m,drift_cm_per_m,"
         "return_to_start_cm_per_m,drift_variant,reason\n";
  for (const CampaignRow& r : results.rows) {
    csv << r.index << "," << csvField(r.scenario) << "," << csvField(r.variant) << "," << r.seed
        << "," << csvField(r.configuration) << "," << r.status << "," << exact(r.ape_m) << ","
        << exact(r.rpe10_m) << "," << exact(r.drift_cm_per_m) << ","
        << exact(r.return_to_start_cm_per_m) << "," << r.drift_variant << ","
        << csvField(r.reason) << "\n";
  }
  return csv.str();
}

std::string neesCsvOf(const CampaignResults& results) {
  if (results.nees.empty()) return "";
  std::ostringstream csv;
  csv << "scenario,variant,configuration,t_s,runs,nees_pos,nees_att,nees_vel,lower,upper\n";
  for (const CampaignNees& n : results.nees) {
    for (const AverageNees& a : n.over_time) {
      csv << csvField(n.scenario) << "," << csvField(n.variant) << "," << csvField(n.configuration)
          << "," << exact(a.t_s) << "," << a.runs << "," << exact(a.pos) << "," << exact(a.att)
          << "," << exact(a.vel) << "," << exact(a.lower) << "," << exact(a.upper) << "\n";
    }
  }
  return csv.str();
}

Json jsonOf(const CampaignResults& results) {
  Json j = Json::object();
  j["reference_configuration"] = results.reference_configuration;
  j["configurations"] = results.configurations;
  j["metrics"] = campaignMetrics();
  Json cells = Json::array();
  for (const CampaignCell& c : results.cells) {
    Json cj = Json::object();
    cj["scenario"] = c.scenario;
    cj["variant"] = c.variant;
    cj["configuration"] = c.configuration;
    cj["drift_variant"] = c.drift_variant;
    cj["completed"] = c.completed;
    cj["failed"] = c.failed;
    cj["missing"] = c.missing;
    cj["failure_rate"] = orNull(c.failureRate());
    Json reasons = Json::object();
    for (const auto& [reason, count] : c.reasons) reasons[reason] = count;
    cj["reasons"] = std::move(reasons);
    Json metrics = Json::object();
    for (const std::string& key : campaignMetrics()) {
      const SampleSummary* s = c.metric(key);
      metrics[key] = s ? summaryJson(*s) : Json();
    }
    cj["metrics"] = std::move(metrics);
    cells.push_back(std::move(cj));
  }
  j["statistics"] = std::move(cells);
  Json comparisons = Json::array();
  for (const CampaignComparison& c : results.comparisons) {
    Json cj = Json::object();
    cj["scenario"] = c.scenario;
    cj["variant"] = c.variant;
    cj["reference"] = c.reference;
    cj["other"] = c.other;
    cj["metric"] = c.metric;
    const PairedDifference& d = c.difference;
    cj["n"] = static_cast<uint64_t>(d.n);
    cj["mean_difference"] = d.n > 0 ? Json(d.mean) : Json();
    cj["std"] = orNull(d.std);
    cj["ci95_low"] = orNull(d.ci_low);
    cj["ci95_high"] = orNull(d.ci_high);
    cj["wins"] = static_cast<uint64_t>(d.wins);
    cj["ties"] = static_cast<uint64_t>(d.ties);
    cj["losses"] = static_cast<uint64_t>(d.losses);
    cj["win_rate"] = d.n > 0 ? Json(d.win_rate) : Json();
    cj["only_reference_ok"] = c.only_reference_ok;
    cj["only_other_ok"] = c.only_other_ok;
    comparisons.push_back(std::move(cj));
  }
  j["comparisons"] = std::move(comparisons);
  Json nees = Json::array();
  for (const CampaignNees& n : results.nees) {
    Json nj = Json::object();
    nj["scenario"] = n.scenario;
    nj["variant"] = n.variant;
    nj["configuration"] = n.configuration;
    nj["runs"] = n.runs;
    Json bins = Json::array();
    for (const AverageNees& a : n.over_time) {
      bins.push_back(Json{{"t_s", a.t_s}, {"runs", a.runs}, {"nees_pos", a.pos},
                          {"nees_att", a.att}, {"nees_vel", a.vel}, {"lower", a.lower},
                          {"upper", a.upper}});
    }
    nj["over_time"] = std::move(bins);
    nees.push_back(std::move(nj));
  }
  j["nees"] = std::move(nees);
  Json rows = Json::array();
  for (const CampaignRow& r : results.rows) {
    Json rj = Json::object();
    rj["index"] = r.index;
    rj["scenario"] = r.scenario;
    rj["variant"] = r.variant;
    rj["seed"] = r.seed;
    rj["configuration"] = r.configuration;
    rj["status"] = r.status;
    rj["reason"] = r.reason;
    for (const std::string& key : campaignMetrics()) rj[key] = orNull(campaignMetric(r, key));
    rj["drift_variant"] = r.drift_variant;
    rj["run_dir"] = r.run_dir;
    rows.push_back(std::move(rj));
  }
  j["runs"] = std::move(rows);
  return j;
}

}  // namespace

CampaignFiles formatCampaignResults(const CampaignResults& results) {
  return {markdownOf(results), csvOf(results), dumpJson(jsonOf(results)) + "\n",
          neesCsvOf(results)};
}

void writeCampaignResults(const CampaignResults& results, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  const CampaignFiles files = formatCampaignResults(results);
  const std::filesystem::path dir(out_dir);
  writeFileAtomically((dir / "campaign.md").string(), files.markdown);
  writeFileAtomically((dir / "campaign.csv").string(), files.csv);
  writeFileAtomically((dir / "campaign.json").string(), files.json);
  if (!files.nees_csv.empty()) {
    writeFileAtomically((dir / "campaign_nees.csv").string(), files.nees_csv);
  }
}

}  // namespace rvio::eval
