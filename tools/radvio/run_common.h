// What the commands that fly or replay share: the scenario and --seed arguments, the --configs
// list, the estimator options and writing a finished run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "rvio/eval/run_folder.h"
#include "rvio/sim/pipeline/run_pipeline.h"
#include "rvio/sim/stream/faults.h"

namespace rvio::tools {

/// Declares the SCENARIO.yaml argument of run, record and sim (read by loadScenario: a missing
/// file is an input error naming it, exit 1).
void addScenarioArgument(CLI::App& cmd, std::string& file, const std::string& help);
/// Declares --seed N, the sensor-noise seed replacing the scenario's.
void addSeedOption(CLI::App& cmd, std::optional<uint64_t>& seed,
                   const std::string& help = "sensor-noise seed, replacing the scenario's seed");

/// Declares --configs on `cmd` (`list`'s value is the default), checked: every name known, none
/// twice.
CLI::Option* addConfigurationsOption(CLI::App& cmd, std::string& list,
                                     const std::string& help = "comma-separated configurations");
/// "rio,vio" -> {"rio", "vio"} (a list addConfigurationsOption has checked).
std::vector<std::string> configurationList(const std::string& list);

/// The options of addEstimatorOptions.
struct EstimatorArgs {
  std::optional<std::string> radar_prior_error_deg;  ///< "X,Y,Z", checked while parsing
  std::optional<std::string> estimator_config;
};
/// Declares --radar-prior-error-deg and --estimator-config on `cmd` (shared by run and replay).
void addEstimatorOptions(CLI::App& cmd, EstimatorArgs& args);
/// Help of --estimator-config (also suite's).
extern const char* const kEstimatorConfigHelp;
/// `base` with the options of addEstimatorOptions applied; throws config::ConfigError on a bad
/// --estimator-config file.
sim::EstimatorSettings estimatorSettings(const EstimatorArgs& args,
                                         sim::EstimatorSettings base = {});

/// Declares --force: replace an earlier complete run in the output folder (docs/run-folders.md).
void addForceOption(CLI::App& cmd, bool& force);
/// Claims the output folder `parent`/`name` (eval::OutputFolder::inside), saying on stderr when
/// it replaces an earlier run. Throws eval::OutputFolderError.
eval::OutputFolder claimRunFolder(const std::string& parent, const std::string& name, bool force);
/// The same for a folder given whole (`radvio record --out DATASET`).
eval::OutputFolder claimFolder(const std::string& dir, bool force, const std::string& what);

/// Prints "  faults injected: name=n ..." (or that none happened).
void printFaultReport(const sim::FaultCounts& counts);

/// Writes the run folder (metrics.json, TUM files, CSVs), draws its figures unless `figures` is
/// false, and prints one line per configuration. Returns the metrics.
eval::RunMetrics finishRun(const std::string& run_dir, const eval::RunOutput& run,
                           const sim::RunPipeline& pipeline, bool figures);

}  // namespace rvio::tools
