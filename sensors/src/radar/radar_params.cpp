#include "rvio/sensors/radar/radar_params.h"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rvio::sensors {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The allowed interval of one key; one table serves YAML reading, validate() and toYaml().
struct Bounds {
  double lo, hi;
  bool open_lo, open_hi;

  bool contains(double x) const {
    return (open_lo ? x > lo : x >= lo) && (open_hi ? x < hi : x <= hi);
  }
  std::string str() const {
    std::ostringstream o;
    o << "in " << (open_lo ? "(" : "[") << lo << ", " << hi << (open_hi ? ")" : "]");
    return o.str();
  }
};
constexpr Bounds kPositive{0, kInf, true, true};
constexpr Bounds kNonNegative{0, kInf, false, true};
constexpr Bounds kOpenDegrees{0, 180, true, true};
constexpr Bounds kDecibels{-300, 300, false, false};

struct DoubleKey {
  const char* key;
  double RadarParams::*member;
  Bounds bounds;
};
struct IntKey {
  const char* key;
  int RadarParams::*member;
  Bounds bounds;
};

const DoubleKey kDoubleKeys[] = {
    {"rate_hz", &RadarParams::rate_hz, kPositive},
    {"chirp_duration_ms", &RadarParams::chirp_duration_ms, kPositive},
    {"max_range_m", &RadarParams::max_range_m, kPositive},
    {"min_range_m", &RadarParams::min_range_m, kNonNegative},
    {"range_resolution_m", &RadarParams::range_resolution_m, kPositive},
    {"v_max_mps", &RadarParams::v_max_mps, kPositive},
    {"doppler_resolution_mps", &RadarParams::doppler_resolution_mps, kPositive},
    {"az_resolution_deg", &RadarParams::az_resolution_deg, kOpenDegrees},
    {"el_resolution_deg", &RadarParams::el_resolution_deg, kOpenDegrees},
    {"fov_az_deg", &RadarParams::fov_az_deg, kOpenDegrees},
    {"fov_el_deg", &RadarParams::fov_el_deg, kOpenDegrees},
    {"snr_at_1m_db", &RadarParams::snr_at_1m_db, kDecibels},
    {"snr_threshold_db", &RadarParams::snr_threshold_db, kDecibels},
    {"gain_at_fov_edge_db", &RadarParams::gain_at_fov_edge_db, {-100, 0, false, false}},
    {"snr_fluctuation_db", &RadarParams::snr_fluctuation_db, {0, 30, false, false}},
    {"bearing_noise_scale", &RadarParams::bearing_noise_scale, {0, 100, false, false}},
    {"false_alarms_per_scan", &RadarParams::false_alarms_per_scan, {0, 1000, false, false}},
    {"ghost_loss_db", &RadarParams::ghost_loss_db, {0, 300, false, false}},
};
const IntKey kIntKeys[] = {
    {"angle_fft_bins", &RadarParams::angle_fft_bins, {2, 4096, false, false}},
    {"rays_per_bin", &RadarParams::rays_per_bin, {1, 16, false, false}},
    {"max_points", &RadarParams::max_points, {1, 1e6, false, false}},
};

template <class T>
config::Check<T> within(Bounds b) {
  return [b](const T& x) { return b.contains(static_cast<double>(x)) ? std::string() : b.str(); };
}

// relations between keys: {key, problem} of the first impossible combination, or {"", ""}
std::pair<std::string, std::string> crossKeyProblem(const RadarParams& p) {
  if (p.min_range_m >= p.max_range_m) return {"min_range_m", "must be < max_range_m"};
  if (p.range_resolution_m >= p.max_range_m) return {"range_resolution_m", "must be < max_range_m"};
  if (p.doppler_resolution_mps >= 2.0 * p.v_max_mps) {
    return {"doppler_resolution_mps", "must be < 2 v_max_mps"};
  }
  if (p.chirp_duration_ms * 1e-3 > 1.0 / p.rate_hz) {
    return {"chirp_duration_ms", "must not exceed the frame period 1000 / rate_hz"};
  }
  return {"", ""};
}

// the shortest decimal that reads back to the same double (0.078, not 0.078000000000000003)
std::string shortestDecimal(double x) {
  char buf[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace

void RadarParams::read(config::MapReader& r) {
  for (const DoubleKey& k : kDoubleKeys) r.optional(k.key, this->*k.member, within<double>(k.bounds));
  for (const IntKey& k : kIntKeys) r.optional(k.key, this->*k.member, within<int>(k.bounds));
  r.optional("multipath_ghosts", multipath_ghosts);
  r.optional("multipath_triangles", multipath_triangles);
  r.optional("peak_grouping", peak_grouping);
  double noise = 0.0;
  if (r.optional("doppler_noise_std_mps", noise, within<double>(kPositive))) {
    doppler_noise_std_mps = noise;
  }
  const auto [key, problem] = crossKeyProblem(*this);
  if (!key.empty()) r.fail(key, problem);
}

void RadarParams::validate() const {
  auto complain = [](const char* key, const Bounds& b, double value) {
    std::ostringstream msg;
    msg << "radar parameter '" << key << "' must be " << b.str() << ", got " << value;
    throw std::invalid_argument(msg.str());
  };
  for (const DoubleKey& k : kDoubleKeys) {
    if (!k.bounds.contains(this->*k.member)) complain(k.key, k.bounds, this->*k.member);
  }
  for (const IntKey& k : kIntKeys) {
    if (!k.bounds.contains(this->*k.member)) complain(k.key, k.bounds, this->*k.member);
  }
  if (doppler_noise_std_mps && !kPositive.contains(*doppler_noise_std_mps)) {
    complain("doppler_noise_std_mps", kPositive, *doppler_noise_std_mps);
  }
  const auto [key, problem] = crossKeyProblem(*this);
  if (!key.empty()) throw std::invalid_argument("radar parameter '" + key + "' " + problem);
}

void RadarParams::write(YAML::Emitter& out) const {
  for (const DoubleKey& k : kDoubleKeys) {
    out << YAML::Key << k.key << YAML::Value << shortestDecimal(this->*k.member);
  }
  for (const IntKey& k : kIntKeys) out << YAML::Key << k.key << YAML::Value << this->*k.member;
  out << YAML::Key << "multipath_ghosts" << YAML::Value << multipath_ghosts;
  out << YAML::Key << "multipath_triangles" << YAML::Value << multipath_triangles;
  out << YAML::Key << "peak_grouping" << YAML::Value << peak_grouping;
  if (doppler_noise_std_mps) {
    out << YAML::Key << "doppler_noise_std_mps" << YAML::Value
        << shortestDecimal(*doppler_noise_std_mps);
  }
}

std::string RadarParams::toYaml(int indent) const {
  YAML::Emitter e;
  e << YAML::BeginMap;
  write(e);
  e << YAML::EndMap;
  const std::string pad(static_cast<size_t>(indent), ' ');
  std::istringstream lines(e.c_str());
  std::ostringstream o;
  for (std::string line; std::getline(lines, line);) o << pad << line << "\n";
  return o.str();
}

}  // namespace rvio::sensors
