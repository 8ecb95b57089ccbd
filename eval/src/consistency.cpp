#include "rvio/eval/consistency.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rvio/eval/association.h"
#include "rvio/eval/statistics.h"

namespace rvio::eval {

namespace {

const char* kCovarianceHeader =
    "t,vx,vy,vz,pos_xx,pos_xy,pos_xz,pos_yy,pos_yz,pos_zz,att_xx,att_xy,att_xz,att_yy,att_yz,"
    "att_zz,vel_xx,vel_xy,vel_xz,vel_yy,vel_yz,vel_zz";
const char* kNeesHeader = "t,nees_pos,nees_att,nees_vel";

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(path + ": cannot be written");
}

// The numeric rows of a CSV with the given header; every row must have `columns` numbers.
std::vector<std::vector<double>> readNumbers(const std::string& path, const std::string& header,
                                             size_t columns) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be opened");
  std::string line;
  if (!std::getline(in, line) || line != header) {
    throw std::runtime_error(path + ":1: the header must be " + header);
  }
  std::vector<std::vector<double>> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<double> row;
    for (size_t begin = 0;;) {  // an empty cell is a value that is not finite (NaN)
      const size_t end = std::min(line.find(',', begin), line.size());
      const std::string cell = line.substr(begin, end - begin);
      char* stop = nullptr;
      const double x = cell.empty() ? std::numeric_limits<double>::quiet_NaN()
                                    : std::strtod(cell.c_str(), &stop);
      if (!cell.empty() && *stop != '\0') {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + cell +
                                 "' is not a number");
      }
      row.push_back(x);
      if (end == line.size()) break;
      begin = end + 1;
    }
    if (row.size() != columns) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " +
                               std::to_string(row.size()) + " values, expected " +
                               std::to_string(columns));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// ",x" with 9 significant digits, or "," alone for a value that is not finite (the run folder's
// CSV files hold finite numbers or empty cells).
void appendValue(std::ostringstream& out, double x) {
  out << ',';
  if (!std::isfinite(x)) return;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  out << buf;
}

void appendUpper(std::ostringstream& out, const Eigen::Matrix3d& P) {
  for (int r = 0; r < 3; ++r) {
    for (int c = r; c < 3; ++c) appendValue(out, P(r, c));
  }
}

Eigen::Matrix3d fromUpper(const std::vector<double>& row, size_t at) {
  Eigen::Matrix3d P;
  for (int r = 0; r < 3; ++r) {
    for (int c = r; c < 3; ++c) P(r, c) = P(c, r) = row[at++];
  }
  return P;
}

TimeNs stampOf(double t_s) { return static_cast<TimeNs>(std::llround(t_s * 1e9)); }

double nees(const Eigen::Vector3d& d, const Eigen::Matrix3d& P) {
  const Eigen::LLT<Eigen::Matrix3d> llt(P);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return d.dot(llt.solve(d));
}

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

/// Log of a unit quaternion as a rotation vector (the shorter way round).
Eigen::Vector3d logOf(Eigen::Quaterniond q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  return 2.0 * std::atan2(s, q.w()) / s * q.vec();
}

}  // namespace

void writeCovarianceCsv(const std::string& path, const std::vector<CovarianceRecord>& rows) {
  std::ostringstream out;
  out << kCovarianceHeader << "\n";
  char buf[32];
  for (const CovarianceRecord& r : rows) {
    std::snprintf(buf, sizeof buf, "%.9f", nsToSeconds(r.t_ns));
    out << buf;
    for (int i = 0; i < 3; ++i) appendValue(out, r.v_B(i));
    appendUpper(out, r.P_pos);
    appendUpper(out, r.P_att);
    appendUpper(out, r.P_vel);
    out << "\n";
  }
  writeText(path, out.str());
}

std::vector<CovarianceRecord> readCovarianceCsv(const std::string& path) {
  std::vector<CovarianceRecord> out;
  for (const std::vector<double>& row : readNumbers(path, kCovarianceHeader, 22)) {
    CovarianceRecord r;
    r.t_ns = stampOf(row[0]);
    r.v_B = Eigen::Vector3d(row[1], row[2], row[3]);
    r.P_pos = fromUpper(row, 4);
    r.P_att = fromUpper(row, 10);
    r.P_vel = fromUpper(row, 16);
    out.push_back(r);
  }
  return out;
}

std::vector<NeesRecord> computeNees(const Trajectory& ground_truth,
                                    const Trajectory& estimate,
                                    const std::vector<CovarianceRecord>& covariance) {
  std::vector<NeesRecord> out;
  if (ground_truth.size() < 2 || estimate.empty()) return out;
  const TimeNs gt_begin = ground_truth.front().t_ns, gt_end = ground_truth.back().t_ns;
  constexpr TimeNs kHalfStep = 5'000'000;  // ±5 ms for the truth's velocity
  constexpr TimeNs kMaxGap = 20'000'000;
  const auto inside = [&](TimeNs t) { return t >= gt_begin && t <= gt_end; };

  // the frame alignment at the first estimate pose: translation and rotation about z
  const StampedPose& e0 = estimate.front();
  if (!inside(e0.t_ns)) return out;
  const StampedPose g0 = groundTruthAt(ground_truth, e0.t_ns, kMaxGap);
  const Eigen::Matrix3d R_align(
      Eigen::AngleAxisd(yawOf(g0.q_IB) - yawOf(e0.q_IB), Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d t_align = g0.p_IB_I - R_align * e0.p_IB_I;
  const Eigen::Quaterniond q_align(R_align);

  for (const CovarianceRecord& c : covariance) {
    const auto it = std::lower_bound(
        estimate.begin(), estimate.end(), c.t_ns,
        [](const StampedPose& p, TimeNs t) { return p.t_ns < t; });
    if (it == estimate.end() || it->t_ns != c.t_ns || !inside(c.t_ns)) continue;
    const StampedPose truth = groundTruthAt(ground_truth, c.t_ns, kMaxGap);
    const TimeNs before = std::max(gt_begin, c.t_ns - kHalfStep);
    const TimeNs after = std::min(gt_end, c.t_ns + kHalfStep);
    if (after <= before) continue;
    const Eigen::Vector3d v_I = (groundTruthAt(ground_truth, after, kMaxGap).p_IB_I -
                                 groundTruthAt(ground_truth, before, kMaxGap).p_IB_I) /
                                nsToSeconds(after - before);
    const Eigen::Quaterniond q_est = (q_align * it->q_IB).normalized();
    const Eigen::Vector3d d_pos = truth.p_IB_I - (R_align * it->p_IB_I + t_align);
    const Eigen::Vector3d d_att = logOf(q_est.conjugate() * truth.q_IB.normalized());
    const Eigen::Vector3d d_vel = truth.q_IB.normalized().conjugate() * v_I - c.v_B;
    NeesRecord n;
    n.t_ns = c.t_ns;
    n.pos = nees(d_pos, R_align * c.P_pos * R_align.transpose());  // P in the aligned frame
    n.att = nees(d_att, c.P_att);
    n.vel = nees(d_vel, c.P_vel);
    out.push_back(n);
  }
  return out;
}

void writeNeesCsv(const std::string& path, const std::vector<NeesRecord>& rows) {
  std::ostringstream out;
  out << kNeesHeader << "\n";
  char buf[32];
  for (const NeesRecord& r : rows) {
    std::snprintf(buf, sizeof buf, "%.9f", nsToSeconds(r.t_ns));
    out << buf;
    appendValue(out, r.pos);
    appendValue(out, r.att);
    appendValue(out, r.vel);
    out << "\n";
  }
  writeText(path, out.str());
}

std::vector<NeesRecord> readNeesCsv(const std::string& path) {
  std::vector<NeesRecord> out;
  for (const std::vector<double>& row : readNumbers(path, kNeesHeader, 4)) {
    out.push_back({stampOf(row[0]), row[1], row[2], row[3]});
  }
  return out;
}

std::vector<AverageNees> averageNees(const std::vector<std::vector<NeesRecord>>& runs,
                                     double bin_s) {
  if (!(bin_s > 0)) throw std::invalid_argument("averageNees: bin_s must be > 0");
  struct Sum {
    int runs = 0;
    double pos = 0, att = 0, vel = 0;
  };
  std::map<long, Sum> bins;
  for (const std::vector<NeesRecord>& run : runs) {
    if (run.empty()) continue;
    long last_bin = -1;
    for (const NeesRecord& r : run) {
      const long bin = static_cast<long>(std::floor(nsToSeconds(r.t_ns - run.front().t_ns) / bin_s));
      if (bin == last_bin) continue;  // the run's first record in the bin
      if (!std::isfinite(r.pos) || !std::isfinite(r.att) || !std::isfinite(r.vel)) continue;
      last_bin = bin;
      Sum& s = bins[bin];
      ++s.runs;
      s.pos += r.pos;
      s.att += r.att;
      s.vel += r.vel;
    }
  }
  std::vector<AverageNees> out;
  for (const auto& [bin, s] : bins) {
    AverageNees a;
    a.t_s = static_cast<double>(bin) * bin_s;
    a.runs = s.runs;
    a.pos = s.pos / s.runs;
    a.att = s.att / s.runs;
    a.vel = s.vel / s.runs;
    a.lower = chiSquareQuantile(0.025, 3.0 * s.runs) / s.runs;
    a.upper = chiSquareQuantile(0.975, 3.0 * s.runs) / s.runs;
    out.push_back(a);
  }
  return out;
}

}  // namespace rvio::eval
