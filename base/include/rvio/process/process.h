// Running a child program without a shell: arguments go to posix_spawnp as
// they are, so no path or name is ever interpreted by /bin/sh.
#pragma once

#include <string>
#include <vector>

namespace rvio::process {

struct ProcessResult {
  int exit_code = -1;  ///< the program's exit status; 128 + N if killed by signal N
  std::string output;  ///< stdout and stderr, interleaved
};

/// Runs argv[0] (searched on PATH if it has no '/') with argv; waits for it. Throws
/// std::runtime_error if it cannot be started.
ProcessResult runProcess(const std::vector<std::string>& argv);

}  // namespace rvio::process
