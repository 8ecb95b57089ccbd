// radvio plot RUN_DIR: the figures of a run (tools/plot_run.py, matplotlib) in RUN_DIR/figures/.
#include <iostream>

#include "args.h"
#include "command.h"
#include "rvio/eval/plots.h"

namespace rvio::tools {
namespace {

int runPlot(const std::vector<std::string>& args) {
  ArgParser p("radvio plot",
              "Draw the figures of a run folder into RUN_DIR/figures/ (xy.png, radar_updates.png,\n"
              "radar_extrinsic.png) with tools/plot_run.py and the system python3 + matplotlib.\n"
              "Missing input files are skipped (see README, 'Run folder').");
  p.positional("RUN_DIR", "a run folder (DIR/<scenario>/ of radvio run)", 1)
      .option("python", "EXE", "Python interpreter", eval::systemPython())
      .option(
          "script", "PATH", "plotting script", std::string(RVIO_SOURCE_DIR) + "/tools/plot_run.py");
  try {
    if (!p.parse(args)) return 0;
  } catch (const UsageError& e) {
    std::cerr << "radvio plot: " << e.what() << "\n\n" << p.help();
    return 2;
  }
  const rvio::process::ProcessResult r =
      eval::runPlotScript(p.get("script"), p.positionals()[0], p.get("python"));
  std::cout << r.output;
  return r.exit_code == 0 ? 0 : 1;
}

const CommandRegistration reg{"plot", &runPlot};

}  // namespace
}  // namespace rvio::tools
