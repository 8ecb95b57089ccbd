// A whole short scenario flown twice by `radvio run` (figures included) gives the same run
// folder: the same files, byte for byte, except the fields measured on the clock, named here:
// `real_time_factor`, `ms_per_image`, `ms_per_radar_scan` in metrics.json and the
// "Real-time factor" column of results.md / results.csv. Nothing else may differ.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/files.h"
#include "support/radvio_process.h"

namespace {

namespace fs = std::filesystem;

const std::string kClockMask = "<clock>";
const std::string kClockColumn = "Real-time factor";

/// metrics.json with the clock-dependent values replaced by a mask.
std::string maskMetricsJson(const std::string& text, int* masked) {
  const std::regex clock_key("(\"(real_time_factor|ms_per_image|ms_per_radar_scan)\": )[^,\\n}]+");
  *masked = static_cast<int>(std::distance(
      std::sregex_iterator(text.begin(), text.end(), clock_key), std::sregex_iterator()));
  return std::regex_replace(text, clock_key, "$1" + kClockMask);
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, sep);) cells.push_back(cell);
  return cells;
}

std::string join(const std::vector<std::string>& cells, char sep) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) out += (i ? std::string(1, sep) : "") + cells[i];
  return out;
}

/// A table (CSV rows, or the rows of each markdown table) with the cells of its clock column
/// masked: the column is found by its header, in every table of the file.
std::string maskClockColumn(const std::string& text, char sep, int* masked) {
  std::stringstream in(text);
  std::string out;
  int column = -1;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells = split(line, sep);
    if (line.find(sep) == std::string::npos) {
      column = -1;  // a line outside a table ends it
    } else if (column < 0) {
      for (size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].find(kClockColumn) != std::string::npos) column = static_cast<int>(i);
      }
    } else if (column < static_cast<int>(cells.size()) &&
               cells[column].find("---") == std::string::npos) {
      cells[column] = kClockMask;
      line = join(cells, sep);
      ++*masked;
    }
    out += line + "\n";
  }
  return out;
}

std::set<std::string> relativeFiles(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), dir).string());
  }
  return files;
}

TEST(RunDeterminism, AShortScenarioFlownTwiceWritesTheSameRunFolder) {
  const std::string name = "forest2_short";
  const std::string file = std::string(RVIO_SOURCE_DIR) + "/scenarios/short/" + name + ".yaml";
  const fs::path tmp = fs::path(RVIO_TEST_TMP_DIR) / "run_determinism";
  fs::remove_all(tmp);
  for (const char* run : {"a", "b"}) {
    const auto r = rvio::test_support::radvio({"run", file, "--out", (tmp / run).string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const fs::path a = tmp / "a" / name, b = tmp / "b" / name;
  const std::set<std::string> files = relativeFiles(a);
  EXPECT_EQ(files, relativeFiles(b));
  for (const char* f : {"metrics.json", "results.md", "results.csv", "groundtruth.tum",
                        "radvio.tum", "radvio_updates.csv", "figures/xy.png"}) {
    EXPECT_TRUE(files.count(f)) << f;  // the comparison covers the whole run folder
  }
  int masked_json = 0, masked_tables = 0;
  for (const std::string& f : files) {
    std::string text_a = rvio::test_support::readFile((a / f).string());
    std::string text_b = rvio::test_support::readFile((b / f).string());
    ASSERT_FALSE(text_a.empty()) << f;
    if (f == "metrics.json") {
      int n = 0;
      text_a = maskMetricsJson(text_a, &masked_json);
      text_b = maskMetricsJson(text_b, &n);
    } else if (f == "results.csv" || f == "results.md") {
      int n = 0;
      const char sep = f == "results.csv" ? ',' : '|';
      text_a = maskClockColumn(text_a, sep, &masked_tables);
      text_b = maskClockColumn(text_b, sep, &n);
    }
    EXPECT_TRUE(text_a == text_b) << f << " differs between two runs of " << name;
  }
  // the masks hit what they name: the run's factor + 2 timings per configuration; one row each
  EXPECT_EQ(masked_json, 1 + 2 * 4);
  EXPECT_EQ(masked_tables, 2);
}

}  // namespace
