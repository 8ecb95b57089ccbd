// radvio table RUN_DIRS... --out DIR: the paper's results table from runs' metrics.json.
#include <iostream>

#include "args.h"
#include "command.h"
#include "rvio/eval/results_table.h"

namespace rvio::tools {
namespace {

int runTable(const std::vector<std::string>& args) {
  ArgParser p("radvio table",
              "Write DIR/results.md and DIR/results.csv, the paper's results table (Sequence,\n"
              "Length, then APE, RPE 10 m and final drift for RIO, VIO, RadVIO, RRxIO; best per\n"
              "row in bold, x for a failure, - where a metric cannot be computed), from the\n"
              "metrics.json of each run folder. Rows follow the paper (forest1-4, indoor_dark1-2,\n"
              "indoor_fog1-2, field1-2, then the others as given). Prints results.md.");
  p.positional(
       "RUN_DIR", "run folders (DIR/<scenario>/ of radvio run) or metrics.json files", -1, 1)
      .option("out", "DIR", "where results.md and results.csv go", std::string("."))
      .flag("keep-order", "rows in the order given instead of the paper's");
  try {
    if (!p.parse(args)) return 0;
  } catch (const UsageError& e) {
    std::cerr << "radvio table: " << e.what() << "\n\n" << p.help();
    return 2;
  }
  std::vector<eval::RunMetrics> runs = eval::readRuns(p.positionals());
  if (!p.has("keep-order")) runs = eval::inPaperOrder(std::move(runs));
  const eval::ResultsTable table = eval::writeResultsTable(runs, p.get("out"));
  std::cout << table.markdown;
  return 0;
}

const CommandRegistration reg{"table", &runTable};

}  // namespace
}  // namespace rvio::tools
