#include "rvio/eval/results_table.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "table_text.h"

namespace rvio::eval {

const std::vector<std::pair<std::string, std::string>>& paperConfigurations() {
  static const std::vector<std::pair<std::string, std::string>> configs = {
      {"rio", "RIO"}, {"vio", "VIO"}, {"radvio", "RadVIO"}, {"rrxio", "RRxIO"}};
  return configs;
}

std::vector<RunMetrics> inPaperOrder(std::vector<RunMetrics> runs) {
  static const std::vector<std::string> order = {"forest1",
                                                 "forest2",
                                                 "forest3",
                                                 "forest4",
                                                 "indoor_dark1",
                                                 "indoor_dark2",
                                                 "indoor_fog1",
                                                 "indoor_fog2",
                                                 "field1",
                                                 "field2"};
  const auto rank = [&](const RunMetrics& r) {
    const auto it = std::find(order.begin(), order.end(), r.scenario);
    return static_cast<size_t>(it - order.begin());
  };
  std::stable_sort(runs.begin(), runs.end(), [&](const RunMetrics& a, const RunMetrics& b) {
    return rank(a) < rank(b);
  });
  return runs;
}

namespace {

using namespace table_text;

const char* kFailed = "×";
const char* kNotComputable = "−";

using MetricOf =
    std::function<std::optional<double>(const RunMetrics&, const ConfigurationMetrics&)>;

struct Group {
  std::string title;  // e.g. "APE" (column titles: "APE RIO", ...)
  std::string unit;   // e.g. "m"
  MetricOf metric;
};

std::string orDash(const std::optional<double>& x, int decimals) {
  return x ? fixed(*x, decimals) : kNotComputable;
}

// The cells of one metric group in one row; `best` marks the lowest values.
struct Cells {
  std::vector<std::string> text;
  std::vector<bool> best;
};

Cells groupCells(const RunMetrics& run, const Group& g) {
  Cells c;
  std::vector<std::optional<double>> shown;
  for (const auto& [key, title] : paperConfigurations()) {
    const ConfigurationMetrics* cm = run.find(key);
    std::optional<double> v;
    if (!cm) {
      c.text.push_back(kNotComputable);
    } else if (cm->failed) {
      c.text.push_back(kFailed);
    } else if (const auto x = g.metric(run, *cm)) {
      c.text.push_back(fixed(*x, 3));
      v = std::stod(c.text.back());  // compare what is printed: ties at 3 decimals share the bold
    } else {
      c.text.push_back(kNotComputable);
    }
    shown.push_back(v);
  }
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& v : shown) {
    if (v && *v < lowest) lowest = *v;
  }
  for (const auto& v : shown) c.best.push_back(v && *v == lowest);
  return c;
}

std::vector<Group> mainGroups() {
  return {
      {"APE", "m", [](const RunMetrics&, const ConfigurationMetrics& c) { return c.ape_m; }},
      {"RPE", "m", [](const RunMetrics&, const ConfigurationMetrics& c) { return c.rpe10_m; }},
      {"Drift",
       "cm/m",
       [](const RunMetrics& r, const ConfigurationMetrics& c) {
         return r.drift_variant == "return_to_start" ? c.return_to_start_cm_per_m
                                                     : c.drift_cm_per_m;
       }},
  };
}

Group allPairsGroup() {
  return {"RPE all-pairs", "m", [](const RunMetrics&, const ConfigurationMetrics& c) {
            return c.rpe10_all_pairs_m;
          }};
}

std::string sequenceName(const RunMetrics& run) {
  return run.drift_variant == "return_to_start" ? run.scenario + " †" : run.scenario;
}

void appendGroup(std::vector<std::string>& md,
                 std::vector<std::string>& csv,
                 const RunMetrics& run,
                 const Group& g) {
  const Cells c = groupCells(run, g);
  for (size_t i = 0; i < c.text.size(); ++i) {
    md.push_back(c.best[i] ? "**" + c.text[i] + "**" : c.text[i]);
    csv.push_back(c.text[i]);
  }
}

void appendGroupTitles(std::vector<std::string>& md,
                       std::vector<std::string>& csv,
                       const Group& g) {
  for (const auto& [key, title] : paperConfigurations()) {
    md.push_back(g.title + " " + title);
    csv.push_back(g.title + " " + title + " [" + g.unit + "]");
  }
}

}  // namespace

ResultsTable formatResultsTable(const std::vector<RunMetrics>& runs) {
  const std::vector<Group> groups = mainGroups();
  const Group all_pairs = allPairsGroup();
  const size_t n_configs = paperConfigurations().size();
  std::ostringstream md, csv;

  // main table, the paper's layout
  std::vector<std::string> md_head = {"Sequence", "Length [m]"};
  std::vector<std::string> csv_head = {"Sequence", "Length [m]"};
  for (const Group& g : groups) appendGroupTitles(md_head, csv_head, g);
  std::vector<std::string> unused_titles;  // markdown gives all-pairs a table of its own
  appendGroupTitles(unused_titles, csv_head, all_pairs);
  csv_head.push_back("Duration [s]");
  csv_head.push_back("Real-time factor");

  md << "# Results\n\n"
     << "APE [m] after alignment by the first pose · RPE [m] over 10 m, consecutive segments, "
        "pairs "
        "from the estimate (evo's default), RMSE · final position relative drift [cm/m] of the "
        "ground-truth path length. Best per row in bold; × the configuration failed; − cannot be "
        "computed. † drift is the return-to-start variant ‖p_N − p₀‖ / L (the paper's fog "
        "protocol).\n\n"
     << markdownRow(md_head) << markdownRule(1, md_head.size() - 1);
  for (size_t i = 0; i < csv_head.size(); ++i) csv << (i ? "," : "") << csvField(csv_head[i]);
  csv << "\n";

  for (const RunMetrics& run : runs) {
    std::vector<std::string> md_row = {sequenceName(run), orDash(run.length_m, 0)};
    std::vector<std::string> csv_row = md_row;
    for (const Group& g : groups) appendGroup(md_row, csv_row, run, g);
    std::vector<std::string> unused;
    appendGroup(unused, csv_row, run, all_pairs);
    csv_row.push_back(orDash(run.duration_s, 1));
    csv_row.push_back(orDash(run.real_time_factor, 2));
    md << markdownRow(md_row);
    for (size_t i = 0; i < csv_row.size(); ++i) csv << (i ? "," : "") << csvField(csv_row[i]);
    csv << "\n";
  }

  // all-pairs RPE, labelled, beside the main table
  std::vector<std::string> ap_head = {"Sequence"};
  for (const auto& [key, title] : paperConfigurations()) ap_head.push_back(title);
  md << "\n## RPE over 10 m, all pairs (pairs from the estimate, ±1 m; evo --all_pairs) [m]\n\n"
     << markdownRow(ap_head) << markdownRule(1, n_configs);
  for (const RunMetrics& run : runs) {
    std::vector<std::string> row = {run.scenario}, unused;
    appendGroup(row, unused, run, all_pairs);
    md << markdownRow(row);
  }

  // runs: time and failures
  md << "\n## Runs\n\n"
     << markdownRow({"Sequence", "Length [m]", "Duration [s]", "Real-time factor"})
     << markdownRule(1, 3);
  for (const RunMetrics& run : runs) {
    md << markdownRow({run.scenario,
                       orDash(run.length_m, 1),
                       orDash(run.duration_s, 1),
                       orDash(run.real_time_factor, 2)});
  }
  std::ostringstream failures;
  for (const RunMetrics& run : runs) {
    for (const ConfigurationMetrics& c : run.configurations) {
      if (c.failed) {
        failures << "- " << run.scenario << " / " << c.name << ": " << c.failure_reason << "\n";
      }
    }
  }
  if (!failures.str().empty()) md << "\nFailures (×):\n\n" << failures.str();
  return {md.str(), csv.str()};
}

std::vector<RunMetrics> readRuns(const std::vector<std::string>& run_dirs_or_files) {
  std::vector<RunMetrics> runs;
  for (const std::string& entry : run_dirs_or_files) {
    const std::filesystem::path p(entry);
    if (!std::filesystem::exists(p)) {
      throw std::runtime_error(entry + ": no such run folder or metrics.json file");
    }
    const std::filesystem::path file = std::filesystem::is_directory(p) ? p / "metrics.json" : p;
    if (!std::filesystem::exists(file)) {
      throw std::runtime_error(file.string() + ": not found (is " + entry + " a run folder?)");
    }
    runs.push_back(readRunMetrics(file.string()));
  }
  return runs;
}

ResultsTable writeResultsTable(const std::vector<RunMetrics>& runs, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  const ResultsTable table = formatResultsTable(runs);
  for (const auto& [name, text] :
       {std::make_pair("results.md", &table.markdown), std::make_pair("results.csv", &table.csv)}) {
    const std::string path = (std::filesystem::path(out_dir) / name).string();
    std::ofstream out(path);
    out << *text;
    if (!out.flush()) throw std::runtime_error(path + ": cannot be written");
  }
  return table;
}

}  // namespace rvio::eval
