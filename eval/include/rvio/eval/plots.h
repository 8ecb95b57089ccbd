// Figures of a run: tools/plot_run.py (matplotlib, PNG) run on a run folder, writing
// RUN_DIR/figures/. The files it reads are documented in docs/metrics.md ("Run folder").
#pragma once

#include <string>

#include "rvio/process/process.h"

namespace rvio::eval {

/// Debian's interpreter /usr/bin/python3 (it has python3-matplotlib) if it exists, else "python3".
std::string systemPython();

/// True if `python` can import `module` (e.g. "matplotlib").
bool pythonHasModule(const std::string& python, const std::string& module);

/// Runs `python script run_dir`; the script's exit code and output (it exits 0 and says what it
/// skipped when files are missing). Throws if the interpreter cannot be started.
process::ProcessResult runPlotScript(const std::string& script,
                            const std::string& run_dir,
                            const std::string& python = systemPython());

}  // namespace rvio::eval
