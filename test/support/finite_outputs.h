// Checks that every number in a run's output files is finite: TUM files (space-separated numbers,
// nothing else), CSV files (a header line, then comma-separated fields: a field that reads as a
// number must be finite — "nan", "inf" are problems — while text cells such as a name or "×" are
// allowed) and JSON files (parsed; every number finite). One line per problem, empty when all is
// well.
#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "rvio/eval/json_io.h"
#include "support/files.h"

namespace rvio::test_support {

/// 1: a finite number, 0: a non-finite one (nan, inf), -1: not a number.
inline int numberKind(const std::string& field) {
  char* end = nullptr;
  const double x = std::strtod(field.c_str(), &end);
  if (end == field.c_str() || *end != '\0') return -1;
  return std::isfinite(x) ? 1 : 0;
}

inline void checkJsonNumbers(const nlohmann::ordered_json& j,
                             const std::string& where,
                             std::vector<std::string>& problems) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    problems.push_back(where + ": non-finite number");
  } else if (j.is_array()) {
    for (const auto& item : j) checkJsonNumbers(item, where, problems);
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) checkJsonNumbers(value, where + "." + key, problems);
  }
}

/// Problems of one file (by its extension: .tum, .csv, .json; others are skipped). `files` counts
/// the files checked.
inline std::vector<std::string> nonFiniteOutputs(const std::string& dir, int* files = nullptr) {
  namespace fs = std::filesystem;
  std::vector<std::string> problems;
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    const std::string path = entry.path().string();
    if (ext == ".json") {
      ++checked;
      try {
        checkJsonNumbers(eval::parseJson(readFile(path), path), path, problems);
      } catch (const std::exception& e) {
        problems.push_back(path + ": " + e.what());
      }
      continue;
    }
    if (ext != ".tum" && ext != ".csv") continue;
    ++checked;
    std::istringstream lines(readFile(path));
    int line_no = 0;
    for (std::string line; std::getline(lines, line);) {
      ++line_no;
      if (line.empty() || line[0] == '#' || (ext == ".csv" && line_no == 1)) continue;
      std::istringstream fields(line);
      const char sep = ext == ".csv" ? ',' : ' ';
      for (std::string field; std::getline(fields, field, sep);) {
        if (field.empty() && ext == ".csv") continue;  // a missing value (e.g. an empty scan)
        const int kind = numberKind(field);
        if (kind == 0 || (kind == -1 && ext == ".tum")) {
          problems.push_back(path + ":" + std::to_string(line_no) + ": '" + field +
                             "' is not a finite number");
          break;
        }
      }
    }
  }
  if (files) *files = checked;
  return problems;
}

}  // namespace rvio::test_support
