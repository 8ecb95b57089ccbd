#include "rvio/eval/trajectory.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "rvio/core/file_read.h"

namespace rvio::eval {

void writeTum(const std::string& path, const Trajectory& trajectory) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot be written");
  std::fprintf(f, "# timestamp tx ty tz qx qy qz qw\n");
  for (const StampedPose& s : trajectory) {
    const Eigen::Quaterniond q = s.q_IB.normalized();
    // seconds from integer nanoseconds without going through a double for the integer part
    const long long sec = static_cast<long long>(s.t_ns / kNsPerSecond);
    const long long ns = static_cast<long long>(s.t_ns % kNsPerSecond);
    std::fprintf(f,
                 "%s%lld.%09lld %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n",
                 (s.t_ns < 0 && sec == 0) ? "-" : "",
                 sec,
                 ns < 0 ? -ns : ns,
                 s.p_IB_I.x(),
                 s.p_IB_I.y(),
                 s.p_IB_I.z(),
                 q.x(),
                 q.y(),
                 q.z(),
                 q.w());
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

namespace {

// One number token; from_chars is locale-independent and reads nan/inf.
bool parseNumber(const std::string& token, double& value) {
  const char* begin = token.data();
  const char* end = token.data() + token.size();
  if (begin != end && *begin == '+') ++begin;
  const auto r = std::from_chars(begin, end, value);
  return r.ec == std::errc() && r.ptr == end;
}

// int64 nanoseconds reach 9.22e9 s; the stamps of every clock in use are far inside.
constexpr double kMaxStampS = 9e9;

}  // namespace

Trajectory readTum(const std::string& path, NonFiniteValues non_finite) {
  return parseTum(readFile(path, kTrajectoryFile), path, non_finite);
}

Trajectory parseTum(const std::string& text, const std::string& path, NonFiniteValues non_finite) {
  std::istringstream in(text);
  Trajectory out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    const auto where = [&] { return path + ":" + std::to_string(line_no) + ": "; };
    std::istringstream s(line);
    std::vector<std::string> tokens;
    for (std::string token; s >> token;) tokens.push_back(token);
    if (tokens.size() != 8) {
      throw std::runtime_error(where() + "expected 8 numbers 't tx ty tz qx qy qz qw', got " +
                               std::to_string(tokens.size()) + " columns");
    }
    double v[8];
    bool all_finite = true;
    for (int i = 0; i < 8; ++i) {
      if (!parseNumber(tokens[i], v[i])) {
        throw std::runtime_error(where() + "column " + std::to_string(i + 1) + " '" + tokens[i] +
                                 "' is not a number");
      }
      if (!std::isfinite(v[i])) {
        if (i == 0) throw std::runtime_error(where() + "non-finite timestamp");
        if (non_finite == NonFiniteValues::kReject) {
          throw std::runtime_error(where() + "non-finite value");
        }
        all_finite = false;
      }
    }
    if (std::abs(v[0]) > kMaxStampS) {
      throw std::runtime_error(where() + "timestamp " + tokens[0] + " s is out of range (at most " +
                               "9e9 s from 0: int64 nanoseconds)");
    }
    StampedPose p;
    p.t_ns = secondsToNs(v[0]);
    p.p_IB_I = Eigen::Vector3d(v[1], v[2], v[3]);
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (all_finite && std::abs(q.norm() - 1.0) > 1e-3) {
      throw std::runtime_error(where() + "quaternion is not unit length");
    }
    p.q_IB = all_finite ? q.normalized() : q;
    if (!out.empty() && p.t_ns <= out.back().t_ns) {
      throw std::runtime_error(where() + "timestamps must increase strictly");
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace rvio::eval
