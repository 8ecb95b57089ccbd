// bench_radar_update: cost of one radar scan in thread CPU time, mean and p99 over many scans.
//   radvio: per-point Doppler IEKF updates (+ lock-out test) and voxel insertion, on the full
//           state of 25 features with the radar block (102 error states);
//   rrxio:  the REVE ego-velocity step alone, and with its 3-D velocity update.
// Scans of 16, 32 and 64 points over the field of view, 10 % outliers. Target: radvio ≤ 0.5 ms.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "rvio/estimator/math/so3.h"
#include "rvio/estimator/radar/radar_fusion.h"

namespace {

using namespace rvio;
using namespace rvio::estimator;

double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

FilterState benchState(bool radar_block) {
  FilterState x(StateLayout(25, radar_block));
  x.nav.v_B = Vec3(3.0, 0.4, -0.2);
  x.nav.q_IB = expQuat(Vec3(0.05, -0.02, 0.8));
  x.nav.p_IB_I = Vec3(10.0, -4.0, 1.5);
  for (auto& f : x.features) {
    f.active = true;
    f.inv_distance = 0.3;
  }
  const int n = x.layout.dim();
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n) * 0.02;
  x.P = a * a.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
  return x;
}

RadarScan benchScan(const FilterState& x, int n, uint64_t k) {
  RadarScan scan;
  scan.t_ns = static_cast<TimeNs>(k) * 100'000'000;
  const Vec3 v_R = x.radar.q_BS.conjugate() * x.nav.v_B;
  for (int i = 0; i < n; ++i) {
    const double u = std::fmod(0.618034 * (i + 13 * k), 1.0),
                 w = std::fmod(0.414214 * (i + 7 * k), 1.0);
    const double az = (u - 0.5) * 2.0, el = (w - 0.5) * 1.6;
    RadarPoint p;
    p.p_R = (2.0 + 0.25 * i) *
            Vec3(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
    p.snr_db = 15.0;
    p.v_r = -p.p_R.normalized().dot(v_R) + 0.04 * std::sin(12.9898 * (i + k));
    if (i % 10 == 9) p.v_r += 2.5;  // outlier
    scan.points.push_back(p);
  }
  return scan;
}

struct Figures {
  double mean_ms, p99_ms;
};

template <class F>
Figures timeScans(int scans, F&& one) {
  std::vector<double> ms;
  for (int k = 0; k < scans; ++k) ms.push_back(one(k));
  std::sort(ms.begin(), ms.end());
  double sum = 0.0;
  for (double m : ms) sum += m;
  return {sum / scans, ms[static_cast<size_t>(0.99 * (scans - 1))]};
}

}  // namespace

int main() {
  constexpr int kScans = 2000;
  for (const int points : {16, 32, 64}) {
    // radvio: state copied outside the timed region
    const FilterState radvio_state = benchState(true);
    radar::RadarFusion radvio(radar::RadarFusionConfig::preset("radvio"), radvio_state.radar);
    const Figures r = timeScans(kScans, [&](int k) {
      FilterState x = radvio_state;
      // flying 0.3 m per scan around a 15 m circle: the map is filled and pruned as in a flight
      x.nav.p_IB_I = Vec3(15.0 * std::cos(0.02 * k), 15.0 * std::sin(0.02 * k), 1.5);
      const RadarScan scan = benchScan(x, points, static_cast<uint64_t>(k));
      const double t0 = cpuMs();
      radvio.update(x, scan, Vec3(0.1, -0.2, 0.3));
      return cpuMs() - t0;
    });

    const FilterState rrxio_state = benchState(false);
    const radar::RadarFusionConfig rrxio_config = radar::RadarFusionConfig::preset("rrxio");
    const Figures e = timeScans(kScans, [&](int k) {
      const RadarScan scan = benchScan(rrxio_state, points, static_cast<uint64_t>(k));
      const double t0 = cpuMs();
      const radar::EgoVelocityEstimate est =
          radar::estimateEgoVelocity(scan, rrxio_config.ego_velocity);
      const double dt = cpuMs() - t0;
      if (!est.usable())
        std::printf("  (ego-velocity rejected a scan: %s)\n", radar::toString(est.status).c_str());
      return dt;
    });
    radar::RadarFusion rrxio(rrxio_config, rrxio_state.radar);
    const Figures f = timeScans(kScans, [&](int k) {
      FilterState x = rrxio_state;
      const RadarScan scan = benchScan(x, points, static_cast<uint64_t>(k));
      const double t0 = cpuMs();
      rrxio.update(x, scan, Vec3(0.1, -0.2, 0.3));
      return cpuMs() - t0;
    });
    std::printf(
        "bench_radar_update: %2d points/scan, %d scans, state %d (radvio) / %d (rrxio)\n"
        "  radvio per-point Doppler scan:     mean %.3f ms  p99 %.3f ms  (target <= 0.5 ms)\n"
        "  rrxio ego-velocity step:           mean %.3f ms  p99 %.3f ms\n"
        "  rrxio ego-velocity + 3-D update:   mean %.3f ms  p99 %.3f ms\n"
        "  voxel map at the end: %zu voxels, %zu points\n",
        points,
        kScans,
        radvio_state.layout.dim(),
        rrxio_state.layout.dim(),
        r.mean_ms,
        r.p99_ms,
        e.mean_ms,
        e.p99_ms,
        f.mean_ms,
        f.p99_ms,
        radvio.voxelMap().voxelCount(),
        radvio.voxelMap().pointCount());
  }
  return 0;
}
