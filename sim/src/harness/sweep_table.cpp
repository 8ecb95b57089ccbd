// The sweep's results: read from the variants' run folders, written as sweep.md and sweep.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "rvio/eval/run_metrics.h"
#include "rvio/sim/harness/sweep.h"

namespace rvio::sim {

namespace {

namespace fs = std::filesystem;

/// Means of the radar_points and doppler_inliers columns of <config>_updates.csv (header
/// t,radar_points,doppler_inliers[,speed]); nullopt without the file or rows.
std::pair<std::optional<double>, std::optional<double>> radarMeans(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return {};
  double points = 0, inliers = 0;
  size_t rows = 0;
  while (std::getline(in, line)) {
    double t, p, i;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &p, &i) != 3) continue;
    points += p;
    inliers += i;
    ++rows;
  }
  if (rows == 0) return {};
  return {points / rows, inliers / rows};
}

std::string number(const std::optional<double>& x, const char* format) {
  if (!x || !std::isfinite(*x)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, *x);
  return buf;
}

std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

const SweepPoint* find(const std::vector<SweepPoint>& points, const std::string& value,
                       const std::string& config) {
  for (const SweepPoint& p : points) {
    if (p.value == value && p.configuration == config) return &p;
  }
  return nullptr;
}

}  // namespace

std::vector<SweepPoint> collectSweepPoints(const std::vector<SweepVariant>& variants,
                                           const std::string& runs_dir,
                                           const std::vector<std::string>& configurations) {
  std::vector<SweepPoint> points;
  for (const SweepVariant& v : variants) {
    const fs::path dir = fs::path(runs_dir) / v.name;
    std::optional<eval::RunMetrics> metrics;
    std::string unreadable;
    try {
      metrics = eval::readRunMetrics((dir / "metrics.json").string());
    } catch (const std::exception& e) {
      unreadable = e.what();
    }
    for (const std::string& c : configurations) {
      SweepPoint p;
      p.value = v.value;
      p.configuration = c;
      const eval::ConfigurationMetrics* m = metrics ? metrics->find(c) : nullptr;
      if (!m) {
        p.status = "no result";
        p.reason = metrics ? "not in metrics.json" : unreadable;
        points.push_back(p);
        continue;
      }
      p.status = m->failed ? "failed" : "ok";
      p.reason = m->failure_reason;
      p.ape_m = m->ape_m;
      p.rpe10_m = m->rpe10_m;
      p.drift_cm_per_m = m->drift_cm_per_m;
      std::tie(p.radar_points_per_scan, p.radar_inliers_per_scan) =
          radarMeans((dir / (c + "_updates.csv")).string());
      points.push_back(p);
    }
  }
  return points;
}

std::vector<SweepPoint> meanOverSeeds(const std::vector<std::vector<SweepPoint>>& per_seed) {
  if (per_seed.size() == 1) return per_seed.front();
  std::vector<SweepPoint> out;
  if (per_seed.empty()) return out;
  for (size_t i = 0; i < per_seed.front().size(); ++i) {
    SweepPoint p = per_seed.front()[i];
    p.reason.clear();
    const auto mean = [&](std::optional<double> SweepPoint::*field) -> std::optional<double> {
      double sum = 0;
      int n = 0;
      for (const auto& seed : per_seed) {
        const SweepPoint& q = seed[i];
        if (q.status == "ok" && q.*field && std::isfinite(*(q.*field))) {
          sum += *(q.*field);
          ++n;
        }
      }
      return n > 0 ? std::optional<double>(sum / n) : std::nullopt;
    };
    int ok = 0, failed = 0;
    std::string reasons;
    for (const auto& seed : per_seed) {
      const SweepPoint& q = seed[i];
      ok += q.status == "ok";
      if (q.status == "ok") continue;
      ++failed;
      const std::string why = q.status + (q.reason.empty() ? "" : " (" + q.reason + ")");
      if (reasons.find(why) == std::string::npos) reasons += (reasons.empty() ? "" : "; ") + why;
    }
    p.status = ok > 0 ? "ok" : per_seed.front()[i].status;
    for (auto field : {&SweepPoint::ape_m, &SweepPoint::rpe10_m, &SweepPoint::drift_cm_per_m,
                       &SweepPoint::radar_points_per_scan, &SweepPoint::radar_inliers_per_scan}) {
      p.*field = ok > 0 ? mean(field) : per_seed.front()[i].*field;
    }
    if (failed > 0) {
      p.reason = std::to_string(failed) + "/" + std::to_string(per_seed.size()) +
                 " seeds failed: " + reasons;
    }
    out.push_back(p);
  }
  return out;
}

SweepTable writeSweepTable(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                           const std::vector<std::string>& configurations,
                           const std::string& out_dir) {
  std::vector<std::string> values;
  for (const SweepPoint& p : points) {
    if (std::find(values.begin(), values.end(), p.value) == values.end()) values.push_back(p.value);
  }
  SweepTable t;
  std::ostringstream md;
  md << "# Sweep " << sweepName(spec) << ": " << spec.parameter << "\n\n"
     << "Base `" << spec.base_file << "`";
  for (const auto& [k, v] : spec.fixed) md << ", `" << k << "=" << v << "`";
  if (spec.duration_s) md << ", flights cropped to " << *spec.duration_s << " s";
  md << ". × failed (reason below), − not computable, ? no result.\n";
  const auto table = [&](const char* title, std::optional<double> SweepPoint::*field,
                         const char* format, bool mark_failed) {
    md << "\n" << title << "\n\n| " << spec.parameter << " |";
    for (const std::string& c : configurations) md << " " << c << " |";
    md << "\n|---|";
    for (size_t i = 0; i < configurations.size(); ++i) md << "---:|";
    md << "\n";
    for (const std::string& v : values) {
      md << "| " << v << " |";
      for (const std::string& c : configurations) {
        const SweepPoint* p = find(points, v, c);
        std::string cell = "?";
        if (p && p->status != "no result") {
          cell = number(p->*field, format);
          if (cell.empty()) cell = "−";
          if (mark_failed && p->status == "failed") cell = "× (" + cell + ")";
        }
        md << " " << cell << " |";
      }
      md << "\n";
    }
  };
  table("**APE [m]** (in brackets: the value of a failed run)", &SweepPoint::ape_m, "%.3f", true);
  table("**RPE 10 m [m]**", &SweepPoint::rpe10_m, "%.3f", true);
  table("**Final drift [cm/m]**", &SweepPoint::drift_cm_per_m, "%.2f", true);
  table("**Radar points per scan** (mean)", &SweepPoint::radar_points_per_scan, "%.1f", false);
  table("**Doppler inliers per scan** (mean)", &SweepPoint::radar_inliers_per_scan, "%.1f", false);
  bool any_failed = false;
  for (const SweepPoint& p : points) {
    if (p.status == "ok" && p.reason.empty()) continue;  // ok, or ok on some seeds only
    if (!any_failed) md << "\nFailures:\n\n";
    any_failed = true;
    md << "- " << spec.parameter << " = " << p.value << ", " << p.configuration << ": " << p.status
       << (p.reason.empty() ? "" : " (" + p.reason + ")") << "\n";
  }
  t.markdown = md.str();

  std::ostringstream csv;
  csv << "value,configuration,status,ape_m,rpe10_m,drift_cm_per_m,radar_points_per_scan,"
         "radar_inliers_per_scan,reason\n";
  for (const SweepPoint& p : points) {
    csv << csvText(p.value) << "," << p.configuration << "," << p.status << ","
        << number(p.ape_m, "%.6g") << "," << number(p.rpe10_m, "%.6g") << ","
        << number(p.drift_cm_per_m, "%.6g") << "," << number(p.radar_points_per_scan, "%.6g")
        << "," << number(p.radar_inliers_per_scan, "%.6g") << "," << csvText(p.reason) << "\n";
  }
  t.csv = csv.str();
  fs::create_directories(out_dir);
  for (const auto& [file, text] : {std::pair<std::string, const std::string*>{"sweep.md", &t.markdown},
                                   {"sweep.csv", &t.csv}}) {
    const std::string path = (fs::path(out_dir) / file).string();
    std::ofstream out(path);
    out << *text;
    if (!out.flush()) throw std::runtime_error(path + ": cannot be written");
  }
  return t;
}

}  // namespace rvio::sim
