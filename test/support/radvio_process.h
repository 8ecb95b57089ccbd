// Runs the `radvio` program without a shell and captures its output (tests of subcommands).
#pragma once

#include <string>
#include <vector>

#include "rvio/process/process.h"

namespace rvio::test_support {

/// `radvio args...`: exit code (128 + N if killed by signal N) and interleaved stdout/stderr.
inline rvio::process::ProcessResult radvio(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {RVIO_RADVIO_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  return rvio::process::runProcess(argv);
}

}  // namespace rvio::test_support
