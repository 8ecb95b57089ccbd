// File and process helpers for tests that run the `radvio` program.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace rvio::test_support {

/// The whole file as bytes ("" if it cannot be read).
inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `radvio <args>` through the shell; the exit code, or -1 if it did not exit normally
/// (a crash).
inline int runRadvio(const std::string& args) {
  const int status = std::system((std::string(RVIO_RADVIO_EXE) + " " + args).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace rvio::test_support
