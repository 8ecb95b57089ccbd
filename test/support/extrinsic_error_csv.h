// Reads a run folder's <config>_extrinsic_error.csv (t,rotation_error_deg,translation_error_m) and
// prints the rotation error over time (the tests of the perturbed radar prior).
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/radvio_process.h"

namespace rvio::test_support {

struct ExtrinsicErrorRow {
  double t_s = 0.0, rotation_deg = 0.0, translation_m = 0.0;
};

/// The rows; empty if the file is missing or its header is not the expected one.
inline std::vector<ExtrinsicErrorRow> readExtrinsicErrorCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<ExtrinsicErrorRow> rows;
  if (!std::getline(in, line) || line != "t,rotation_error_deg,translation_error_m") return rows;
  while (std::getline(in, line)) {
    ExtrinsicErrorRow r;
    char c1 = 0, c2 = 0;
    std::istringstream s(line);
    if (s >> r.t_s >> c1 >> r.rotation_deg >> c2 >> r.translation_m) rows.push_back(r);
  }
  return rows;
}

/// The row at or after `t_s` (the last one if none).
inline const ExtrinsicErrorRow& rowAt(const std::vector<ExtrinsicErrorRow>& rows, double t_s) {
  for (const ExtrinsicErrorRow& r : rows) {
    if (r.t_s >= t_s) return r;
  }
  return rows.back();
}

/// "t = 0.1 s: 80.00 deg, t = 5 s: ..." every `step_s` seconds, and the final row.
inline void printRotationError(const std::vector<ExtrinsicErrorRow>& rows, double step_s) {
  if (rows.empty()) return;
  std::printf("radar rotation error over time:");
  for (double t = rows.front().t_s; t < rows.back().t_s; t += step_s) {
    std::printf(" %.0f s %.2f°,", t, rowAt(rows, t).rotation_deg);
  }
  std::printf(" final (%.1f s) %.2f°\n", rows.back().t_s, rows.back().rotation_deg);
}

struct PriorRun {
  rvio::process::ProcessResult process;
  std::vector<ExtrinsicErrorRow> rows;  ///< of radvio, printed every `print_step_s`
};

/// `radvio run SCENARIO --out OUT --configs radvio EXTRA...` into a fresh OUT, and radvio's
/// rotation error over time from OUT/NAME/radvio_extrinsic_error.csv.
inline PriorRun runRadvioPrior(const std::string& scenario,
                               const std::string& name,
                               const std::string& out,
                               const std::vector<std::string>& extra,
                               double print_step_s) {
  std::filesystem::remove_all(out);
  std::vector<std::string> args = {"run", scenario, "--out", out, "--configs", "radvio"};
  args.insert(args.end(), extra.begin(), extra.end());
  PriorRun r{radvio(args), {}};
  r.rows = readExtrinsicErrorCsv(out + "/" + name + "/radvio_extrinsic_error.csv");
  printRotationError(r.rows, print_step_s);
  return r;
}

}  // namespace rvio::test_support
