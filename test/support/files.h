// File helpers for tests that read what the `radvio` program wrote.
#pragma once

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

}  // namespace rvio::test_support
