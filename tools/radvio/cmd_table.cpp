// radvio table RUN_DIRS... --out DIR: the paper's results table from runs' metrics.json.
#include <iostream>
#include <memory>

#include "command.h"
#include "rvio/eval/results_table.h"

namespace rvio::tools {
namespace {

struct TableArgs {
  std::vector<std::string> runs;
  std::string out = ".";
  bool keep_order = false;
};

int runTable(const TableArgs& args) {
  std::vector<eval::RunMetrics> runs = eval::readRuns(args.runs);
  if (!args.keep_order) runs = eval::inPaperOrder(std::move(runs));
  const eval::ResultsTable table = eval::writeResultsTable(runs, args.out);
  std::cout << table.markdown;
  return 0;
}

CommandRun defineTable(CLI::App& cmd) {
  auto args = std::make_shared<TableArgs>();
  cmd.footer("Write DIR/results.md and DIR/results.csv, the paper's results table (Sequence,\n"
             "Length, then APE, RPE 10 m and final drift for RIO, VIO, RadVIO, RRxIO; best per\n"
             "row in bold, x for a failure, - where a metric cannot be computed), from the\n"
             "metrics.json of each run folder. Rows follow the paper (forest1-4, indoor_dark1-2,\n"
             "indoor_fog1-2, field1-2, then the others as given). Prints results.md.");
  // not checked while parsing: a missing folder is an input error naming it (exit 1)
  cmd.add_option("RUN_DIR", args->runs,
                 "run folders (DIR/<scenario>/ of radvio run) or metrics.json files")
      ->required()
      ->type_name("");
  cmd.add_option("--out", args->out, "where results.md and results.csv go")
      ->type_name("DIR")
      ->capture_default_str();
  cmd.add_flag("--keep-order", args->keep_order, "rows in the order given instead of the paper's");
  return [args] { return runTable(*args); };
}

const CommandRegistration reg{"table", &defineTable};

}  // namespace
}  // namespace rvio::tools
