// What `radvio run` and `radvio replay` share: the --configs list and writing a finished run.
#pragma once

#include <string>
#include <vector>

#include "args.h"
#include "rvio/sim/stream/faults.h"
#include "rvio/sim/pipeline/run_pipeline.h"

namespace rvio::tools {

/// "rio,vio" -> {"rio", "vio"}; throws UsageError naming an unknown or repeated configuration.
std::vector<std::string> parseConfigurationList(const std::string& list);

/// Declares --radar-prior-error-deg and --estimator-config on `p` (shared by run and replay).
void addEstimatorOptions(ArgParser& p);
/// Help of --estimator-config (also suite's).
extern const char* const kEstimatorConfigHelp;
/// `base` with the options of addEstimatorOptions applied; throws UsageError on a bad value and
/// config::ConfigError on a bad --estimator-config file.
sim::EstimatorSettings estimatorSettings(const ArgParser& p, sim::EstimatorSettings base = {});

/// Prints "  faults injected: name=n ..." (or that none happened).
void printFaultReport(const sim::FaultCounts& counts);

/// Writes the run folder (metrics.json, TUM files, CSVs), draws its figures unless `figures` is
/// false, and prints one line per configuration. Returns the metrics.
eval::RunMetrics finishRun(const std::string& run_dir, const eval::RunOutput& run,
                           const sim::RunPipeline& pipeline, bool figures);

}  // namespace rvio::tools
