// The paper's results table from a set of runs (metrics.json files): Sequence, Length, then APE,
// RPE (10 m) and final drift for RIO, VIO, RadVIO and RRxIO.
//
// Cells: the value with 3 decimals; × if the configuration failed; − if the metric cannot be
// computed (null) or the configuration was not run. In results.md the best (lowest) value of each
// metric group in a row is bold (every value tied at 3 decimals). A run whose drift_variant is
// "return_to_start" shows the return-to-start drift in the drift columns, its name marked †.
// results.md adds, labelled, the all-pairs RPE, the per-run duration and real-time factor, and the
// failure reasons; results.csv has the same cells (no bold) with the all-pairs and run columns
// appended.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rvio/eval/run_metrics.h"

namespace rvio::eval {

/// (configuration key in metrics.json, title in the table), in the paper's column order.
const std::vector<std::pair<std::string, std::string>>& paperConfigurations();

/// The runs sorted into the paper's row order (forest1–4, indoor_dark1–2, indoor_fog1–2,
/// field1–2); other scenarios follow in their given order.
std::vector<RunMetrics> inPaperOrder(std::vector<RunMetrics> runs);

struct ResultsTable {
  std::string markdown;
  std::string csv;
};

ResultsTable formatResultsTable(const std::vector<RunMetrics>& runs);

/// Reads RUN_DIR/metrics.json for every entry (an entry may also name a .json file directly).
/// Throws std::runtime_error / JsonError naming the file.
std::vector<RunMetrics> readRuns(const std::vector<std::string>& run_dirs_or_files);

/// Writes OUT_DIR/results.md and OUT_DIR/results.csv (creating OUT_DIR); returns the table.
ResultsTable writeResultsTable(const std::vector<RunMetrics>& runs, const std::string& out_dir);

}  // namespace rvio::eval
