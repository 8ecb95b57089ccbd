#include "rvio/eval/trajectory.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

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
    std::fprintf(f, "%s%lld.%09lld %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n",
                 (s.t_ns < 0 && sec == 0) ? "-" : "", sec, ns < 0 ? -ns : ns, s.p_IB_I.x(),
                 s.p_IB_I.y(), s.p_IB_I.z(), q.x(), q.y(), q.z(), q.w());
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

Trajectory readTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be opened");
  Trajectory out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double v[8];
    for (int i = 0; i < 8; ++i) {
      if (!(s >> v[i])) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) +
                                 ": expected 8 numbers 't tx ty tz qx qy qz qw'");
      }
      if (!std::isfinite(v[i])) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": non-finite value");
      }
    }
    std::string extra;
    if (s >> extra) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) +
                               ": more than 8 columns (expected 't tx ty tz qx qy qz qw')");
    }
    StampedPose p;
    p.t_ns = secondsToNs(v[0]);
    p.p_IB_I = Eigen::Vector3d(v[1], v[2], v[3]);
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) +
                               ": quaternion is not unit length");
    }
    p.q_IB = q.normalized();
    if (!out.empty() && p.t_ns <= out.back().t_ns) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) +
                               ": timestamps must increase strictly");
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace rvio::eval
