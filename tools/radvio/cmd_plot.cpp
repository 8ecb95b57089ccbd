// radvio plot RUN_DIR: the figures of a run (tools/plot_run.py, matplotlib) in RUN_DIR/figures/.
#include <iostream>
#include <memory>

#include "command.h"
#include "rvio/eval/plots.h"

namespace rvio::tools {
namespace {

struct PlotArgs {
  std::string run_dir;
  std::string python = eval::systemPython();
  std::string script = std::string(RVIO_SOURCE_DIR) + "/tools/plot_run.py";
};

int runPlot(const PlotArgs& args) {
  const rvio::process::ProcessResult r = eval::runPlotScript(args.script, args.run_dir, args.python);
  std::cout << r.output;
  return r.exit_code == 0 ? 0 : 1;
}

CommandRun definePlot(CLI::App& cmd) {
  auto args = std::make_shared<PlotArgs>();
  cmd.footer("Draw the figures of a run folder into RUN_DIR/figures/ (xy.png, radar_updates.png,\n"
             "radar_extrinsic.png) with tools/plot_run.py and the system python3 + matplotlib.\n"
             "Missing input files are skipped (see docs/metrics.md, 'Run folder').");
  // not checked while parsing: plot_run.py names a missing folder (an input error, exit 1)
  cmd.add_option("RUN_DIR", args->run_dir, "a run folder (DIR/<scenario>/ of radvio run)")
      ->required()
      ->type_name("");
  cmd.add_option("--python", args->python, "Python interpreter")
      ->type_name("EXE")
      ->capture_default_str();
  cmd.add_option("--script", args->script, "plotting script")
      ->type_name("PATH")
      ->check(CLI::ExistingFile.description(""))
      ->capture_default_str();
  return [args] { return runPlot(*args); };
}

const CommandRegistration reg{"plot", &definePlot};

}  // namespace
}  // namespace rvio::tools
