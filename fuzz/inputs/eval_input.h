// One input of the `tum` and `metrics_json` fuzz targets (and of FuzzRegressions.Tum,
// FuzzRegressions.MetricsJson). Each returns normally for an accepted or refused file (the
// parser's own error) and throws std::logic_error when a promise is broken; anything else
// escapes too, and is a finding.
#pragma once

#include <stdexcept>
#include <string>

#include "rvio/eval/json_io.h"
#include "rvio/eval/run_metrics.h"
#include "rvio/eval/trajectory.h"

namespace rvio::fuzz {

/// eval::parseTum with non-finite values refused and accepted; what it returns has strictly
/// increasing stamps.
inline void tumInput(const std::string& text) {
  for (const eval::NonFiniteValues mode :
       {eval::NonFiniteValues::kReject, eval::NonFiniteValues::kAccept}) {
    try {
      const eval::Trajectory t = eval::parseTum(text, "fuzz.tum", mode);
      for (size_t i = 1; i < t.size(); ++i) {
        if (t[i].t_ns <= t[i - 1].t_ns) throw std::logic_error("stamps not increasing");
      }
    } catch (const std::runtime_error&) {
    }
  }
}

/// metrics.json: parseJson, runMetricsFromJson; what it accepts is written back and must read
/// back the same (the round trip of `radvio table`).
inline void metricsJsonInput(const std::string& text) {
  nlohmann::ordered_json json;
  try {
    json = eval::parseJson(text, "fuzz.json");
  } catch (const eval::JsonError&) {
    return;
  }
  (void)eval::dumpJson(json);
  eval::RunMetrics metrics;
  try {
    metrics = eval::runMetricsFromJson(json, "fuzz.json");
  } catch (const eval::JsonError&) {
    return;
  }
  const std::string written = eval::dumpJson(eval::toJson(metrics));
  const eval::RunMetrics again =
      eval::runMetricsFromJson(eval::parseJson(written, "again.json"), "again.json");
  if (eval::dumpJson(eval::toJson(again)) != written) {
    throw std::logic_error("metrics.json written does not read back the same:\n" + written);
  }
}

}  // namespace rvio::fuzz
