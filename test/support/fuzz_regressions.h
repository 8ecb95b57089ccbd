// The inputs a fuzz target once failed on, kept in test/data/fuzz_regressions/<target>/ and fed
// to the same code as the target (fuzz/inputs/*.h) by the FuzzRegressions.* tests, so that a fix
// stays fixed in the normal (and the sanitizer) build. docs/fuzzing.md.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support/files.h"  // readFile: the bytes of an input

namespace rvio::test_support {

/// The files of test/data/fuzz_regressions/<target>/, sorted; none if it does not exist.
inline std::vector<std::string> fuzzRegressionInputs(const std::string& target) {
  std::vector<std::string> out;
  const std::filesystem::path dir =
      std::filesystem::path(RVIO_SOURCE_DIR) / "test/data/fuzz_regressions" / target;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file()) out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace rvio::test_support
