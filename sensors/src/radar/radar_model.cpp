#include "rvio/sensors/radar/radar_model.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "rvio/sensors/radar/radar_geometry.h"

namespace rvio::sensors {

namespace {
constexpr double kDeg = M_PI / 180.0;
double fromDb(double db) { return std::pow(10.0, db / 10.0); }
}  // namespace

// one ray's return, before merging
struct RadarModel::Return {
  long range_bin = 0;
  long doppler_bin = 0;
  double snr = 0.0;  // linear
  Eigen::Vector3d mu_R = Eigen::Vector3d::UnitX();
  double az = 0.0, el = 0.0;
  int ray = 0;
};

// the returns of one range-Doppler cell that the angular resolution cannot separate
struct RadarModel::Target {
  long range_bin = 0;
  long doppler_bin = 0;
  int index_in_cell = 0;
  double snr = 0.0;                                   // sum of the returns' SNRs
  Eigen::Vector3d weighted_mu = Eigen::Vector3d::Zero();  // Σ snr·μ
  double seed_az = 0.0, seed_el = 0.0;                // the strongest return's bearing
};

RadarModel::RadarModel(const RadarParams& params, const SensorExtrinsics& T_BR, uint64_t seed,
                       const std::string& name)
    : params_(params),
      T_BR_(T_BR),
      noise_(seed, name + ".noise"),
      false_alarm_rng_(seed, name + ".false_alarms") {
  params_.validate();
  T_BR_.q_BS.normalize();
  half_az_ = 0.5 * params_.fov_az_deg * kDeg;
  half_el_ = 0.5 * params_.fov_el_deg * kDeg;
  res_az_ = params_.az_resolution_deg * kDeg;
  res_el_ = params_.el_resolution_deg * kDeg;

  // ray grid: rays_per_bin sub-rays per angle-FFT bin and axis, centred in their sub-bins
  const int n = params_.angle_fft_bins, sub = params_.rays_per_bin;
  const double bin = sineBin();
  auto coordinate = [&](int k, int i) { return bin * (k + (i + 0.5) / sub - 0.5); };
  for (int kw = -n / 2; kw < n - n / 2; ++kw) {
    for (int iw = 0; iw < sub; ++iw) {
      for (int ku = -n / 2; ku < n - n / 2; ++ku) {
        for (int iu = 0; iu < sub; ++iu) {
          const double u = coordinate(ku, iu), w = coordinate(kw, iw);
          if (u * u + w * w >= 1.0) continue;
          const Eigen::Vector3d mu = bearingFromSine(u, w);
          if (inFieldOfView(mu)) rays_R_.push_back(mu);
        }
      }
    }
  }
}

bool RadarModel::inFieldOfView(const Eigen::Vector3d& mu_R) const {
  constexpr double kEps = 1e-12;
  return mu_R.x() > 0.0 && std::abs(azimuth(mu_R)) <= half_az_ + kEps &&
         std::abs(elevation(mu_R)) <= half_el_ + kEps;
}

double RadarModel::gain(double az, double el) const {
  const double a = az / half_az_, e = el / half_el_;
  return fromDb(params_.gain_at_fov_edge_db * (a * a + e * e));
}

bool RadarModel::makeReturn(double range, const Eigen::Vector3d& mu_R, double v_r,
                            double snr_lin, int ray, Return& out) const {
  if (!(range >= params_.min_range_m && range <= params_.max_range_m)) return false;
  if (!(snr_lin > 0.0) || !std::isfinite(snr_lin) || !std::isfinite(v_r)) return false;
  out.range_bin = binIndex(range, params_.range_resolution_m);
  if (out.range_bin * params_.range_resolution_m > params_.max_range_m) return false;
  out.doppler_bin = binIndex(wrapDoppler(v_r, params_.v_max_mps), params_.doppler_resolution_mps);
  out.snr = snr_lin;
  out.mu_R = mu_R;
  out.az = azimuth(mu_R);
  out.el = elevation(mu_R);
  out.ray = ray;
  return true;
}

void RadarModel::collectReturns(const Eigen::Vector3d& origin_I, const Eigen::Matrix3d& R_IR,
                                const Eigen::Vector3d& v_R, const RayCaster& world,
                                std::vector<Return>& out, RadarScanStats& stats) const {
  std::vector<Eigen::Vector3d> dirs_I(rays_R_.size());
  for (size_t k = 0; k < rays_R_.size(); ++k) dirs_I[k] = R_IR * rays_R_[k];
  std::vector<RayHit> hits;
  world.castFan(origin_I, dirs_I, params_.max_range_m, hits);
  stats.rays = static_cast<int>(rays_R_.size());

  const Eigen::Matrix3d R_RI = R_IR.transpose();
  // per-ray share of a filled angle bin: the SNR does not depend on the ray density
  const double scale = fromDb(params_.snr_at_1m_db) / (params_.rays_per_bin * params_.rays_per_bin);
  const double ghost_scale = scale * fromDb(-params_.ghost_loss_db);
  out.reserve(rays_R_.size());
  for (size_t k = 0; k < hits.size(); ++k) {
    const RayHit& h = hits[k];
    if (!h.hit()) continue;
    const Eigen::Vector3d& mu = rays_R_[k];
    const double v_r = radialSpeed(mu, v_R, R_RI * h.velocity_I);
    const double cos_inc = h.hasNormal() ? std::abs(dirs_I[k].dot(h.normal_I)) : 1.0;
    const double r2 = h.distance * h.distance;
    const double g = gain(azimuth(mu), elevation(mu));
    Return ret;
    if (makeReturn(h.distance, mu, v_r, scale * h.reflectivity * cos_inc * g / (r2 * r2),
                   static_cast<int>(k), ret)) {
      out.push_back(ret);
    }
    if (!params_.multipath_ghosts || !h.hasNormal()) continue;
    // specular single bounce: radar -> hit -> second surface -> back the same way; it appears
    // along the first ray at the one-way path length, moving at the path's rate
    const Eigen::Vector3d d2 = dirs_I[k] - 2.0 * dirs_I[k].dot(h.normal_I) * h.normal_I;
    const RayHit h2 = world.cast(h.point_I + 1e-6 * d2, d2, params_.max_range_m - h.distance);
    if (!h2.hit()) continue;
    const double path = h.distance + h2.distance;
    const double cos2 = h2.hasNormal() ? std::abs(d2.dot(h2.normal_I)) : 1.0;
    const double snr2 = ghost_scale * h.reflectivity * h2.reflectivity * cos_inc * cos2 * g /
                        (path * path * path * path);
    const double v2 = v_r + d2.dot(h2.velocity_I - h.velocity_I);
    if (makeReturn(path, mu, v2, snr2, static_cast<int>(k), ret)) {
      out.push_back(ret);
      ++stats.ghosts;
    }
    if (params_.multipath_triangles)
      addTriangles(origin_I, R_RI, v_R, world, k, h, h2, v2, out, stats);
  }
  stats.returns = static_cast<int>(out.size());
}

// Triangle paths of a bounce at A = h towards B = h2: radar → A → B → radar and its reverse, when
// B is in the radar's line of sight. Length L = d1 + d2 + d3 (reported at L / 2), radial speed
// L̇ / 2 = (v2 + v3) / 2 with v2 the mirror path's one-way rate and v3 = B's own radial speed; the
// first arrives from B's bearing, the second along the ray to A. One specular bounce: power
// ∝ ρ_A ρ_B cos_A cos_B √(G_A G_B) / ((d1 + d2)² d3²), with the ghost loss.
void RadarModel::addTriangles(const Eigen::Vector3d& origin_I,
                              const Eigen::Matrix3d& R_RI,
                              const Eigen::Vector3d& v_R,
                              const RayCaster& world,
                              size_t k,
                              const RayHit& h,
                              const RayHit& h2,
                              double v2,
                              std::vector<Return>& out,
                              RadarScanStats& stats) const {
  const Eigen::Vector3d to_b = h2.point_I - origin_I;
  const double d3 = to_b.norm();
  if (!(d3 > 1e-6)) return;
  const Eigen::Vector3d mu_b_I = to_b / d3;
  const RayHit direct = world.cast(origin_I, mu_b_I, d3 + 1e-3);
  if (!direct.hit() || direct.distance < d3 - 1e-3 * std::max(1.0, d3)) return;  // B hidden
  const Eigen::Vector3d mu_b = R_RI * mu_b_I;
  const Eigen::Vector3d& mu_a = rays_R_[k];
  const double v3 = radialSpeed(mu_b, v_R, R_RI * h2.velocity_I);
  const double to_a = h.distance + (h2.point_I - h.point_I).norm();
  const double cos_a = h.hasNormal() ? std::abs(mu_a.dot(R_RI * h.normal_I)) : 1.0;
  const double cos_b = h2.hasNormal() ? std::abs(mu_b_I.dot(h2.normal_I)) : 1.0;
  const double g_b = inFieldOfView(mu_b) ? gain(azimuth(mu_b), elevation(mu_b)) : 0.0;
  const double g = std::sqrt(gain(azimuth(mu_a), elevation(mu_a)) * g_b);
  const double snr = fromDb(params_.snr_at_1m_db - params_.ghost_loss_db) /
                     (params_.rays_per_bin * params_.rays_per_bin) * h.reflectivity *
                     h2.reflectivity * cos_a * cos_b * g / (to_a * to_a * d3 * d3);
  const double half = 0.5 * (to_a + d3), v_tri = 0.5 * (v2 + v3);
  Return ret;
  for (const Eigen::Vector3d* mu : {&mu_b, &mu_a}) {
    if (g_b > 0.0 && makeReturn(half, *mu, v_tri, snr, static_cast<int>(k), ret)) {
      out.push_back(ret);
      ++stats.ghosts;
    }
  }
}

std::vector<RadarModel::Target> RadarModel::mergeCells(std::vector<Return>& returns) const {
  std::sort(returns.begin(), returns.end(), [](const Return& a, const Return& b) {
    if (a.range_bin != b.range_bin) return a.range_bin < b.range_bin;
    if (a.doppler_bin != b.doppler_bin) return a.doppler_bin < b.doppler_bin;
    if (a.snr != b.snr) return a.snr > b.snr;
    return a.ray < b.ray;
  });
  std::vector<Target> targets;
  size_t cell_begin = 0;  // first target of the current cell
  for (size_t k = 0; k < returns.size(); ++k) {
    const Return& r = returns[k];
    if (k == 0 || r.range_bin != returns[k - 1].range_bin ||
        r.doppler_bin != returns[k - 1].doppler_bin) {
      cell_begin = targets.size();
    }
    Target* joined = nullptr;
    for (size_t t = cell_begin; t < targets.size() && !joined; ++t) {
      if (std::abs(r.az - targets[t].seed_az) < res_az_ &&
          std::abs(r.el - targets[t].seed_el) < res_el_) {
        joined = &targets[t];
      }
    }
    if (!joined) {
      Target t;
      t.range_bin = r.range_bin;
      t.doppler_bin = r.doppler_bin;
      t.index_in_cell = static_cast<int>(targets.size() - cell_begin);
      t.seed_az = r.az;
      t.seed_el = r.el;
      targets.push_back(t);
      joined = &targets.back();
    }
    joined->snr += r.snr;
    joined->weighted_mu += r.snr * r.mu_R;
  }
  return targets;
}

std::vector<RadarModel::Target> RadarModel::keepPeaks(const std::vector<Target>& targets) const {
  // targets are sorted by (range bin, Doppler bin): index the cells
  std::unordered_map<uint64_t, std::pair<size_t, size_t>> cells;
  auto key = [](long rb, long db) {
    return (static_cast<uint64_t>(rb) << 32) ^ static_cast<uint32_t>(db);
  };
  for (size_t k = 0; k < targets.size(); ++k) {
    auto [it, fresh] = cells.try_emplace(key(targets[k].range_bin, targets[k].doppler_bin), k, k);
    it->second.second = k + 1;
  }
  std::vector<Target> peaks;
  for (size_t k = 0; k < targets.size(); ++k) {
    const Target& t = targets[k];
    const Eigen::Vector3d mu = t.weighted_mu.normalized();
    const double az = azimuth(mu), el = elevation(mu);
    bool is_peak = true;
    for (long dr = -1; dr <= 1 && is_peak; ++dr) {
      for (long dd = -1; dd <= 1 && is_peak; ++dd) {
        if (dr == 0 && dd == 0) continue;
        const auto it = cells.find(key(t.range_bin + dr, t.doppler_bin + dd));
        if (it == cells.end()) continue;
        for (size_t j = it->second.first; j < it->second.second && is_peak; ++j) {
          if (targets[j].snr <= t.snr) continue;
          const Eigen::Vector3d other = targets[j].weighted_mu.normalized();
          is_peak = std::abs(azimuth(other) - az) >= res_az_ || std::abs(elevation(other) - el) >= res_el_;
        }
      }
    }
    if (is_peak) peaks.push_back(t);
  }
  return peaks;
}

bool RadarModel::measure(const Target& target, uint64_t scan_index, uint32_t draw,
                         RadarPoint& out) const {
  // noise keyed by (scan, cell, target in cell): a change elsewhere in the scene leaves it alone
  const uint64_t cell = (static_cast<uint64_t>(target.range_bin) << 24) ^
                        static_cast<uint64_t>(target.doppler_bin + (1 << 23));
  const uint64_t index = mix64(scan_index) ^ cell;
  const uint32_t sub = 3u * draw;
  const double snr_db =
      10.0 * std::log10(target.snr) + params_.snr_fluctuation_db * noise_.normal(index, sub);
  if (snr_db < params_.snr_threshold_db) return false;

  const Eigen::Vector3d mu = target.weighted_mu.normalized();
  const double k = params_.bearing_noise_scale / std::sqrt(2.0 * fromDb(snr_db));
  const double u = mu.y() + k * std::sin(res_az_) * noise_.normal(index, sub + 1);
  const double w = mu.z() + k * std::sin(res_el_) * noise_.normal(index, sub + 2);
  const int n = params_.angle_fft_bins;
  const double bin = sineBin();
  auto snap = [&](double s) {
    return std::clamp<long>(std::lround(s / bin), -n / 2, n - n / 2 - 1) * bin;
  };
  const double u_q = snap(u), w_q = snap(w);
  if (u_q * u_q + w_q * w_q >= 1.0) return false;
  const Eigen::Vector3d mu_q = bearingFromSine(u_q, w_q);
  if (!inFieldOfView(mu_q)) return false;

  out.p_R = (target.range_bin * params_.range_resolution_m) * mu_q;
  out.v_r = target.doppler_bin * params_.doppler_resolution_mps;
  out.snr_db = snr_db;
  return true;
}

void RadarModel::addFalseAlarms(uint64_t scan_index, std::vector<RadarPoint>& points,
                                RadarScanStats& stats) const {
  const double lambda = params_.false_alarms_per_scan;
  if (lambda <= 0.0) return;
  uint32_t sub = 0;
  auto uniform = [&]() { return false_alarm_rng_.uniform(scan_index, sub++); };
  // Poisson count: Knuth's product of uniforms; normal approximation for large means
  long count = 0;
  if (lambda <= 30.0) {
    const double limit = std::exp(-lambda);
    for (double p = uniform(); p > limit; p *= uniform()) ++count;
  } else {
    count = std::max(0L, std::lround(lambda + std::sqrt(lambda) *
                                                  false_alarm_rng_.normal(scan_index, 1u << 30)));
  }
  const double dr = params_.range_resolution_m, dv = params_.doppler_resolution_mps;
  const long r_lo = std::max(1L, static_cast<long>(std::ceil(params_.min_range_m / dr)));
  const long r_hi = static_cast<long>(std::floor(params_.max_range_m / dr));
  const long d_hi = static_cast<long>(std::floor(params_.v_max_mps / dv));
  const int n = params_.angle_fft_bins;
  const double bin = sineBin();
  auto pick = [&](long lo, long hi) {
    return lo + std::min(hi - lo, static_cast<long>(uniform() * (hi - lo + 1)));
  };
  for (long i = 0; i < count; ++i) {
    const long rb = pick(r_lo, r_hi), db = pick(-d_hi, d_hi);
    for (int attempt = 0; attempt < 32; ++attempt) {  // a bearing cell inside the FoV
      const double u = pick(-n / 2, n - n / 2 - 1) * bin, w = pick(-n / 2, n - n / 2 - 1) * bin;
      if (u * u + w * w >= 1.0 || !inFieldOfView(bearingFromSine(u, w))) continue;
      RadarPoint p;
      p.p_R = (rb * dr) * bearingFromSine(u, w);
      p.v_r = db * dv;
      p.snr_db = params_.snr_threshold_db - 3.0 * std::log(uniform());  // exponential excess
      points.push_back(p);
      ++stats.false_alarms;
      break;
    }
  }
}

RadarScan RadarModel::scan(TimeNs frame_start_ns, uint64_t scan_index, const BodyMotion& motion,
                           const RayCaster& world, RadarScanStats* stats_out) const {
  RadarScanStats stats;
  const Eigen::Matrix3d R_IB = motion.q_IB.normalized().toRotationMatrix();
  const Eigen::Matrix3d R_IR = R_IB * T_BR_.q_BS.toRotationMatrix();
  const Eigen::Vector3d origin_I = motion.p_IB_I + R_IB * T_BR_.p_BS_B;
  const Eigen::Vector3d v_R =
      radarVelocity_R(T_BR_.q_BS, T_BR_.p_BS_B, R_IB.transpose() * motion.v_IB_I, motion.w_IB_B);

  std::vector<Return> returns;
  collectReturns(origin_I, R_IR, v_R, world, returns, stats);
  std::vector<Target> targets = mergeCells(returns);
  stats.targets = static_cast<int>(targets.size());
  if (params_.peak_grouping) targets = keepPeaks(targets);
  stats.peaks = static_cast<int>(targets.size());

  RadarScan scan;
  scan.t_ns = frame_start_ns;
  scan.chirp_duration_ns = static_cast<TimeNs>(std::llround(params_.chirpDurationNs()));
  for (const Target& t : targets) {
    RadarPoint p;
    if (measure(t, scan_index, static_cast<uint32_t>(t.index_in_cell), p)) {
      scan.points.push_back(p);
    }
  }
  stats.detections = static_cast<int>(scan.points.size());
  addFalseAlarms(scan_index, scan.points, stats);

  std::stable_sort(scan.points.begin(), scan.points.end(),
                   [](const RadarPoint& a, const RadarPoint& b) { return a.snr_db > b.snr_db; });
  if (scan.points.size() > static_cast<size_t>(params_.max_points)) {
    stats.dropped_by_cap = static_cast<int>(scan.points.size()) - params_.max_points;
    scan.points.resize(static_cast<size_t>(params_.max_points));
  }
  if (stats_out) *stats_out = stats;
  return scan;
}

}  // namespace rvio::sensors
