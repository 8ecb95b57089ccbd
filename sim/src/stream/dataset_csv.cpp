#include "dataset_csv.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "png_format.h"
#include "rvio/core/file_read.h"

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
  std::string text;
  try {
    text = readFile(path, kDatasetCsvFile);
  } catch (const FileReadError& e) {
    fail(relative, 0, e.problem() + " (" + path + ")");
  }
  return parseCsv(text, relative, columns);
}

std::vector<CsvRow> parseCsv(const std::string& text, const std::string& relative, size_t columns) {
  std::istringstream in(text);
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

std::vector<ImuSample> imuFromCsv(const std::vector<CsvRow>& rows) {
  std::vector<ImuSample> out;
  TimeNs previous = -1;
  for (const CsvRow& row : rows) {
    ImuSample s;
    s.t_ns = parseStamp(kImuCsv, row, 0);
    if (!out.empty()) checkIncreasing(kImuCsv, row, s.t_ns, previous);
    previous = s.t_ns;
    static const char* names[] = {"w_x", "w_y", "w_z", "a_x", "a_y", "a_z"};
    for (int i = 0; i < 3; ++i) s.gyr_B[i] = parseDouble(kImuCsv, row, 1 + i, names[i]);
    for (int i = 0; i < 3; ++i) s.acc_B[i] = parseDouble(kImuCsv, row, 4 + i, names[3 + i]);
    out.push_back(s);
  }
  if (out.empty()) fail(kImuCsv, 0, "has no samples");
  return out;
}

std::vector<GroundTruthState> truthFromCsv(const std::vector<CsvRow>& rows) {
  std::vector<GroundTruthState> out;
  TimeNs previous = -1;
  for (const CsvRow& row : rows) {
    GroundTruthState s;
    s.t_ns = parseStamp(kTruthCsv, row, 0);
    if (!out.empty()) checkIncreasing(kTruthCsv, row, s.t_ns, previous);
    previous = s.t_ns;
    double v[16];
    for (int i = 0; i < 16; ++i) v[i] = parseDouble(kTruthCsv, row, 1 + i, "state");
    s.p_IB_I = {v[0], v[1], v[2]};
    s.q_IB = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
    if (std::abs(s.q_IB.norm() - 1.0) > 1e-6)
      fail(kTruthCsv, row.line, "q_RS is not a unit quaternion");
    s.v_I = {v[7], v[8], v[9]};
    s.b_g = {v[10], v[11], v[12]};
    s.b_a = {v[13], v[14], v[15]};
    out.push_back(s);
  }
  return out;
}

std::vector<ImageRow> imagesFromCsv(const std::vector<CsvRow>& rows) {
  std::vector<ImageRow> out;
  TimeNs previous = -1;
  for (const CsvRow& row : rows) {
    const TimeNs t = parseStamp(kCamCsv, row, 0);
    if (!out.empty()) checkIncreasing(kCamCsv, row, t, previous);
    previous = t;
    const std::string& name = row.fields[1];
    if (name.empty() || name.find('/') != std::string::npos ||
        name.find("..") != std::string::npos) {
      fail(kCamCsv, row.line, "filename '" + name + "' must be a file name inside cam0/data/");
    }
    out.push_back({t, name, row.line});
  }
  return out;
}

std::vector<RadarScan> radarFromCsv(const std::vector<CsvRow>& rows, TimeNs chirp_ns) {
  std::vector<RadarScan> out;
  bool last_was_empty = false;
  for (const CsvRow& row : rows) {
    const TimeNs t = parseStamp(kRadarCsv, row, 0);
    bool empty_marker = true;
    for (int i = 1; i < 6; ++i) empty_marker = empty_marker && row.fields[i].empty();
    const bool new_scan = out.empty() || t != out.back().t_ns;
    if (!new_scan && (empty_marker || last_was_empty)) {
      fail(
          kRadarCsv, row.line, "a scan without points ('stamp,,,,,') must be its stamp's only row");
    }
    if (new_scan && !out.empty() && t < out.back().t_ns) {
      fail(kRadarCsv,
           row.line,
           "timestamp " + std::to_string(t) +
               " is earlier than the scan "
               "before (" +
               std::to_string(out.back().t_ns) + "): rows must be sorted by time");
    }
    if (new_scan) {
      RadarScan scan;
      scan.t_ns = t;
      scan.chirp_duration_ns = chirp_ns;
      out.push_back(scan);
    }
    last_was_empty = empty_marker;
    if (empty_marker) continue;
    RadarPoint p;
    p.p_R = {parseDouble(kRadarCsv, row, 1, "x"),
             parseDouble(kRadarCsv, row, 2, "y"),
             parseDouble(kRadarCsv, row, 3, "z")};
    p.v_r = parseDouble(kRadarCsv, row, 4, "v_r");
    p.snr_db = parseDouble(kRadarCsv, row, 5, "snr");
    out.back().points.push_back(p);
  }
  return out;
}

void pngSize(const std::string& path, const std::string& where, int& width, int& height) {
  const std::string problem = fileProblem(path, kImageFile);
  if (!problem.empty()) throw DatasetError(where + ": image " + path + " " + problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DatasetError(where + ": image " + path + " cannot be opened");
  unsigned char h[26] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  if (in.gcount() != sizeof h || std::memcmp(h, kPngSignature, 8) != 0 ||
      std::memcmp(h + 12, "IHDR", 4) != 0) {
    throw DatasetError(where + ": image " + path + " is not a PNG file");
  }
  width = static_cast<int>(std::min<uint32_t>(readBe32(h + 16), INT32_MAX));
  height = static_cast<int>(std::min<uint32_t>(readBe32(h + 20), INT32_MAX));
  if (h[24] != 8 || h[25] != 0) {
    throw DatasetError(where + ": image " + path + " must be 8-bit grayscale (bit depth " +
                       std::to_string(h[24]) + ", colour type " + std::to_string(h[25]) + ")");
  }
}

}  // namespace rvio::sim::dataset
