#include "run_common.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "args.h"
#include "rvio/eval/plots.h"

namespace rvio::tools {

std::vector<std::string> parseConfigurationList(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  const auto& known = sim::knownConfigurationNames();
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string allowed;
      for (const auto& k : known) allowed += (allowed.empty() ? "" : ", ") + k;
      throw UsageError("--configs: unknown configuration '" + name + "' (allowed: " + allowed +
                       ")");
    }
    if (std::find(out.begin(), out.end(), name) != out.end()) {
      throw UsageError("--configs: '" + name + "' given twice");
    }
    out.push_back(name);
    start = comma + 1;
  }
  return out;
}

namespace {
std::string cell(const std::optional<double>& x, const char* format) {
  if (!x) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, *x);
  return buf;
}
}  // namespace

eval::RunMetrics finishRun(const std::string& run_dir, const eval::RunOutput& run,
                           const sim::RunPipeline& pipeline, bool figures) {
  const eval::RunMetrics m = sim::writeRunResults(run_dir, run, pipeline);
  std::printf("%s: %s m, %s s, real-time factor %s\n", m.scenario.c_str(),
              cell(m.length_m, "%.1f").c_str(), cell(m.duration_s, "%.1f").c_str(),
              cell(m.real_time_factor, "%.2f").c_str());
  for (const eval::ConfigurationMetrics& c : m.configurations) {
    std::printf("  %-7s %-6s APE %s m  RPE10 %s m  drift %s cm/m  %s ms/image  %s ms/scan%s%s\n",
                c.name.c_str(), c.failed ? "FAILED" : "ok", cell(c.ape_m, "%.3f").c_str(),
                cell(c.rpe10_m, "%.3f").c_str(), cell(c.drift_cm_per_m, "%.2f").c_str(),
                cell(c.ms_per_image, "%.2f").c_str(), cell(c.ms_per_radar_scan, "%.3f").c_str(),
                c.failed ? "  reason: " : "", c.failed ? c.failure_reason.c_str() : "");
  }
  if (figures) {
    const eval::ProcessResult r =
        eval::runPlotScript(std::string(RVIO_SOURCE_DIR) + "/tools/plot_run.py", run_dir);
    if (r.exit_code != 0) std::cerr << "figures: " << r.output;
  }
  std::printf("  run folder: %s\n", run_dir.c_str());
  return m;
}

}  // namespace rvio::tools
