#include "dataset_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "png_format.h"

namespace rvio::sim::dataset {

std::string exact(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void fail(const std::string& file, int line, const std::string& what) {
  throw DatasetError(line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what);
}

std::vector<CsvRow> readCsv(const std::string& dir, const std::string& relative, size_t columns) {
  const std::string path = dir + "/" + relative;
  std::ifstream in(path);
  if (!in) fail(relative, 0, "missing or unreadable (" + path + ")");
  std::vector<CsvRow> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1) {
      if (line.empty() || line[0] != '#') {
        fail(relative, 1, "expected a header line starting with '#'");
      }
      continue;
    }
    if (line.empty()) fail(relative, line_no, "empty row");
    CsvRow row;
    row.line = line_no;
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      row.fields.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (row.fields.size() != columns) {
      fail(relative, line_no, "expected " + std::to_string(columns) + " comma-separated fields, got " +
                                  std::to_string(row.fields.size()));
    }
    rows.push_back(std::move(row));
  }
  if (line_no == 0) fail(relative, 0, "empty file (expected a header line)");
  return rows;
}

TimeNs parseStamp(const std::string& file, const CsvRow& row, size_t column) {
  const std::string& f = row.fields[column];
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(f.c_str(), &end, 10);
  if (f.empty() || *end != '\0' || errno == ERANGE || v < 0) {
    fail(file, row.line, "timestamp '" + f + "' is not a non-negative integer of nanoseconds");
  }
  return static_cast<TimeNs>(v);
}

double parseDouble(const std::string& file, const CsvRow& row, size_t column, const char* name) {
  const std::string& f = row.fields[column];
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  if (f.empty() || *end != '\0' || !std::isfinite(v)) {
    fail(file, row.line, std::string("column '") + name + "': '" + f + "' is not a finite number");
  }
  return v;
}

void checkIncreasing(const std::string& file, const CsvRow& row, TimeNs t_ns, TimeNs previous_ns) {
  if (t_ns == previous_ns) {
    fail(file, row.line, "duplicate timestamp " + std::to_string(t_ns));
  }
  if (t_ns < previous_ns) {
    fail(file, row.line, "timestamp " + std::to_string(t_ns) + " is earlier than the row before (" +
                             std::to_string(previous_ns) + "): rows must be sorted by time");
  }
}

void pngSize(const std::string& path, const std::string& where, int& width, int& height) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DatasetError(where + ": image " + path + " is missing or unreadable");
  unsigned char h[26] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  if (in.gcount() != sizeof h || std::memcmp(h, kPngSignature, 8) != 0 ||
      std::memcmp(h + 12, "IHDR", 4) != 0) {
    throw DatasetError(where + ": image " + path + " is not a PNG file");
  }
  width = static_cast<int>(readBe32(h + 16));
  height = static_cast<int>(readBe32(h + 20));
  if (h[24] != 8 || h[25] != 0) {
    throw DatasetError(where + ": image " + path + " must be 8-bit grayscale (bit depth " +
                       std::to_string(h[24]) + ", colour type " + std::to_string(h[25]) + ")");
  }
}

}  // namespace rvio::sim::dataset
