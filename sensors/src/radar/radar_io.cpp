#include "rvio/sensors/radar/radar_io.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rvio::sensors {

void writeRadarCsvHeader(std::ostream& out) { out << kRadarCsvHeader << "\n"; }

void appendRadarCsv(std::ostream& out, const RadarScan& scan) {
  // exact decimal seconds from integer nanoseconds (no double rounding of the stamp)
  const int64_t s = scan.t_ns / 1'000'000'000, ns = scan.t_ns % 1'000'000'000;
  char stamp[48];
  if (scan.t_ns < 0 && ns != 0) {
    std::snprintf(stamp, sizeof stamp, "-%" PRId64 ".%09" PRId64, -s, -ns);
  } else {
    std::snprintf(stamp, sizeof stamp, "%" PRId64 ".%09" PRId64, s, ns < 0 ? -ns : ns);
  }
  char row[160];
  for (const RadarPoint& p : scan.points) {
    std::snprintf(row, sizeof row, "%s,%.6f,%.6f,%.6f,%.6f,%.3f\n", stamp, p.p_R.x(), p.p_R.y(),
                  p.p_R.z(), p.v_r, p.snr_db);
    out << row;
  }
}

std::vector<RadarScan> readRadarCsv(const std::string& path, TimeNs chirp_duration_ns) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  std::vector<RadarScan> scans;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (line_no == 1) {
      if (line != kRadarCsvHeader) {
        throw std::runtime_error(path + ":1: expected the header '" + std::string(kRadarCsvHeader) + "'");
      }
      continue;
    }
    double t_s, x, y, z, v, snr;
    char tail;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf%c", &t_s, &x, &y, &z, &v, &snr,
                    &tail) != 6 ||
        !std::isfinite(t_s + x + y + z + v + snr)) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) +
                               ": expected 6 finite numbers t_s,x,y,z,v_r,snr_db");
    }
    const TimeNs t_ns = static_cast<TimeNs>(std::llround(t_s * 1e9));
    if (scans.empty() || scans.back().t_ns != t_ns) {
      if (!scans.empty() && t_ns < scans.back().t_ns) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": stamps go backwards");
      }
      RadarScan scan;
      scan.t_ns = t_ns;
      scan.chirp_duration_ns = chirp_duration_ns;
      scans.push_back(scan);
    }
    RadarPoint p;
    p.p_R = {x, y, z};
    p.v_r = v;
    p.snr_db = snr;
    scans.back().points.push_back(p);
  }
  return scans;
}

std::string radarYaml(const std::string& name, const RadarParams& params,
                      const SensorExtrinsics& T_BR) {
  std::ostringstream o;
  o.precision(15);
  const Eigen::Quaterniond& q = T_BR.q_BS;
  o << "# FMCW radar: settings of the simulated sensor and its mounting on the body (IMU) frame B.\n"
    << "# Frame R: x boresight, y left, z up. p_B = R_BR p_R + p_BR_B. radar.csv: t_s = frame\n"
    << "# start; the radial speeds refer to mid-chirp, t_s + chirp_duration_ms / 2000.\n"
    << "name: " << name << "\n"
    << "extrinsics:\n"
    << "  q_BR_xyzw: [" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w() << "]\n"
    << "  p_BR_B: [" << T_BR.p_BS_B.x() << ", " << T_BR.p_BS_B.y() << ", " << T_BR.p_BS_B.z()
    << "]\n"
    << "radar:\n"
    << params.toYaml(2);
  return o.str();
}

}  // namespace rvio::sensors
