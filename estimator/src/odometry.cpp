#include "rvio/estimator/odometry.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <opencv2/core.hpp>


namespace rvio::estimator {

namespace {
constexpr TimeNs kNever = std::numeric_limits<TimeNs>::min();

bool finitePoints(const RadarScan& scan) {
  for (const RadarPoint& p : scan.points) {
    if (!p.p_R.allFinite() || !std::isfinite(p.v_r) || !std::isfinite(p.snr_db)) return false;
  }
  return true;
}

/// max − min ≥ 2 over the pixels (else the image counts as black), stopping at the first row that
/// shows it: a normal image is decided in its first rows.
bool hasContrast(const cv::Mat& gray) {
  int lo = 255, hi = 0;
  for (int y = 0; y < gray.rows; ++y) {
    const uchar* row = gray.ptr<uchar>(y);
    for (int x = 0; x < gray.cols; ++x) {
      lo = std::min<int>(lo, row[x]);
      hi = std::max<int>(hi, row[x]);
    }
    if (hi - lo >= 2) return true;
  }
  return false;
}

bool finiteState(const FilterState& s) {
  const NavState& n = s.nav;
  if (!n.p_IB_I.allFinite() || !n.v_B.allFinite() || !n.q_IB.coeffs().allFinite() ||
      !n.acc_bias.allFinite() || !n.gyr_bias.allFinite() || !s.P.allFinite()) {
    return false;
  }
  for (const FeatureState& f : s.features) {
    if (f.active && (!std::isfinite(f.inv_distance) || !f.bearing.quaternion().coeffs().allFinite())) {
      return false;
    }
  }
  return true;
}
}  // namespace

struct Odometry::Impl {
  OdometryConfig cfg;
  Filter filter;
  ImageFrameUpdate image_update;
  radar::RadarFusion radar_update;
  DepthInitializer depth_from_radar;  // radvio: new features' distance from the voxel map
  RadarScanObserver radar_observer;
  ImuBuffer imu;
  TimeNs last_imu_t = kNever;
  TimeNs last_image_t = kNever;
  TimeNs last_radar_t = kNever;
  std::deque<Image> images;
  std::deque<RadarScan> scans;
  Health health;
  std::vector<EstimatorOutput> outputs;
  std::optional<EstimatorOutput> latest;

  explicit Impl(const OdometryConfig& c)
      : cfg(c),
        filter(c.estimator.filter),
        image_update(c.estimator.camera, c.estimator.vision, c.estimator.filter.max_features),
        radar_update(c.radar, c.estimator.filter.radar) {
    if (cfg.radar.mode != radar::RadarMode::kOff && cfg.radar.voxel_depth_init) {
      depth_from_radar = [this](const FilterState& x,
                                const Vec3& bearing_C) -> std::optional<DepthPrior> {
        const std::optional<double> d =
            radar_update.featureDistance(x, bearing_C, cfg.estimator.camera);
        if (!d) return std::nullopt;
        return DepthPrior{*d, cfg.radar.voxel_depth_inv_distance_var_factor};
      };
    }
  }

  void process();
  void processImage(const Image& image);
  void processRadar(const RadarScan& scan);
  bool guard();
  void emit(EstimatorOutput::Source source);
  void diverge(const std::string& reason);
};

Odometry::Odometry(const OdometryConfig& config) {
  config.estimator.validate();
  impl_ = std::make_unique<Impl>(config);
}
Odometry::~Odometry() = default;
Odometry::Odometry(Odometry&&) noexcept = default;
Odometry& Odometry::operator=(Odometry&&) noexcept = default;

bool Odometry::addImu(const ImuSample& s) {
  Impl& m = *impl_;
  if (!s.acc_B.allFinite() || !s.gyr_B.allFinite()) {
    ++m.health.imu_nonfinite;
    return false;
  }
  if (s.t_ns == m.last_imu_t) {
    ++m.health.imu_duplicate;
    return false;
  }
  if (s.t_ns < m.last_imu_t) {
    ++m.health.imu_out_of_order;
    return false;
  }
  m.last_imu_t = s.t_ns;
  ++m.health.imu_samples;
  if (m.health.diverged) return true;
  m.imu.push(s);
  if (!m.filter.initialized()) m.filter.initialize(s.t_ns, s.acc_B);
  m.process();
  return true;
}

bool Odometry::addImage(const Image& image) {
  Impl& m = *impl_;
  if (image.gray.empty() || image.gray.type() != CV_8UC1) {
    ++m.health.images_empty;
    return false;
  }
  if (image.gray.cols != m.cfg.estimator.camera.width || image.gray.rows != m.cfg.estimator.camera.height) {
    ++m.health.images_wrong_size;
    return false;
  }
  if (image.t_ns <= m.last_image_t ||
      (m.filter.initialized() && image.t_ns < m.filter.state().t_ns)) {
    ++m.health.images_late;
    return false;
  }
  if (!m.filter.initialized()) {
    ++m.health.before_init;
    return false;
  }
  if (!hasContrast(image.gray)) {
    ++m.health.images_black;
    return false;
  }
  m.last_image_t = image.t_ns;
  if (m.health.diverged) return true;
  // Shared, not copied: usually processed right away; one still queued after process() is
  // copied, since the caller may reuse its buffer.
  m.images.push_back(Image{image.t_ns, image.gray});
  m.process();
  if (!m.images.empty() && m.images.back().gray.data == image.gray.data) {
    m.images.back().gray = image.gray.clone();
  }
  return true;
}

bool Odometry::addRadar(const RadarScan& scan) {
  Impl& m = *impl_;
  if (!finitePoints(scan) || scan.chirp_duration_ns < 0) {
    ++m.health.radar_invalid;
    return false;
  }
  const TimeNs t = scan.midChirpNs();
  if (t <= m.last_radar_t || (m.filter.initialized() && t < m.filter.state().t_ns)) {
    ++m.health.radar_late;
    return false;
  }
  if (!m.filter.initialized()) {
    ++m.health.before_init;
    return false;
  }
  m.last_radar_t = t;
  if (m.health.diverged) return true;
  m.scans.push_back(scan);
  m.process();
  return true;
}

void Odometry::Impl::process() {
  while (filter.initialized() && !health.diverged) {
    const bool have_image = !images.empty();
    const bool have_scan = !scans.empty();
    if (have_image || have_scan) {
      const bool image_first =
          have_image && (!have_scan || images.front().t_ns <= scans.front().midChirpNs());
      const TimeNs t = image_first ? images.front().t_ns : scans.front().midChirpNs();
      if (t < filter.state().t_ns) {  // overtaken by an IMU-only step
        if (image_first) {
          ++health.images_late;
          images.pop_front();
        } else {
          ++health.radar_late;
          scans.pop_front();
        }
        continue;
      }
      if (imu.newest() < t) return;  // wait for the IMU to cover it
      if (!filter.propagateTo(imu, t)) {  // cannot happen with the buffer kept; never silently
        diverge("IMU buffer does not cover the interval to a measurement");
        return;
      }
      if (image_first) {
        processImage(images.front());
        images.pop_front();
      } else {
        processRadar(scans.front());
        scans.pop_front();
      }
      if (!guard()) return;
      emit(image_first ? EstimatorOutput::Source::kImage : EstimatorOutput::Source::kRadar);
      imu.dropBefore(filter.state().t_ns);
      continue;
    }
    const TimeNs step = secondsToNs(cfg.estimator.imu_only_step_s);
    const TimeNs lag = secondsToNs(cfg.estimator.max_measurement_latency_s);
    if (imu.newest() - filter.state().t_ns < lag + step) return;
    if (!filter.propagateTo(imu, filter.state().t_ns + step)) {
      diverge("IMU buffer does not cover the IMU-only interval");
      return;
    }
    if (!guard()) return;
    emit(EstimatorOutput::Source::kImu);
    imu.dropBefore(filter.state().t_ns);
  }
}

void Odometry::Impl::processImage(const Image& image) {
  ++health.images_processed;
  if (!cfg.estimator.vision.enabled || cfg.estimator.filter.max_features == 0) return;
  FilterState& x = filter.state();
  const FrameUpdateCounts c = image_update.update(x, image, depth_from_radar);
  health.features_tracked = c.update.tracked;
  health.features_failed_alignment = c.update.failed_alignment;
  health.features_failed_tracking = c.update.failed_tracking;
  health.features_not_in_frame = c.update.not_in_frame;
  health.features_added = c.management.added;
  health.features_removed = c.management.removed;
  health.features_active = x.activeFeatureCount();
}

void Odometry::Impl::processRadar(const RadarScan& scan) {
  if (cfg.radar.mode == radar::RadarMode::kOff) {
    ++health.radar_ignored;
    return;
  }
  // ω̄: the raw gyro at the mid-chirp time (radar_fusion.h)
  const Vec3 omega_bar_B = imu.interpolate(filter.state().t_ns).gyr_B;
  const radar::RadarScanReport report = radar_update.update(filter.state(), scan, omega_bar_B);
  if (radar_observer) radar_observer(scan, report);
  bool used = false;
  if (report.processed) {
    used = cfg.radar.mode == radar::RadarMode::kEgoVelocity
               ? report.velocity_update && *report.velocity_update == UpdateStatus::kAccepted
               : report.doppler.accepted > 0;
  }
  if (used) ++health.radar_processed;
}

void Odometry::Impl::diverge(const std::string& reason) {
  health.diverged = true;
  health.diverged_reason = reason;
  images.clear();
  scans.clear();
  // The last good estimate stays the output, now flagged.
  if (latest) {
    latest->health = health;
    outputs.push_back(*latest);
  }
}

namespace {

/// P ⪰ 0 up to round-off: the pivoted LDLᵀ's D ≥ −1e-12 · max diag(P). A negative diagonal entry
/// is the obvious case, but a P can lose definiteness with its diagonal still positive (e.g. a
/// correlation above 1 after an update); the heading's exact-zero variance must still pass.
bool positiveSemiDefinite(const MatX& P) {
  if (P.diagonal().minCoeff() < 0.0) return false;
  const Eigen::LDLT<MatX> ldlt(P);
  if (ldlt.info() != Eigen::Success) return false;
  return ldlt.vectorD().minCoeff() >= -1e-12 * P.diagonal().maxCoeff();
}

}  // namespace

bool Odometry::Impl::guard() {
  FilterState& s = filter.state();
  if (!finiteState(s)) {
    ++health.nan_guard_trips;
    diverge("non-finite state or covariance");
    return false;
  }
  if (s.nav.v_B.norm() > cfg.estimator.health.max_speed_mps) {
    diverge("speed above health.max_speed_mps");
    return false;
  }
  if (s.nav.p_IB_I.norm() > cfg.estimator.health.max_position_m) {
    diverge("position above health.max_position_m");
    return false;
  }
  if (s.P.diagonal().maxCoeff() > cfg.estimator.health.max_covariance) {
    diverge("covariance above health.max_covariance");
    return false;
  }
  if (!positiveSemiDefinite(s.P)) {
    // Numerical loss of positive semi-definiteness: clamp the negative eigenvalues.
    Eigen::SelfAdjointEigenSolver<MatX> es(s.P);
    const VecX ev = es.eigenvalues().cwiseMax(0.0);
    s.P = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
    ++health.non_pd_repairs;
  }
  return true;
}

void Odometry::Impl::emit(EstimatorOutput::Source source) {
  const FilterState& s = filter.state();
  EstimatorOutput o;
  o.t_ns = s.t_ns;
  o.source = source;
  o.q_IB = s.nav.q_IB;
  o.p_IB_I = s.nav.p_IB_I;
  o.v_B = s.nav.v_B;
  o.acc_bias = s.nav.acc_bias;
  o.gyr_bias = s.nav.gyr_bias;
  o.camera = s.camera;
  if (s.layout.has_radar) o.radar = s.radar;
  o.covariance = s.P;
  o.layout = s.layout;
  for (int i = 0; i < s.layout.num_features; ++i) {
    const FeatureState& f = s.features[i];
    if (!f.active) continue;
    FeatureOutput fo;
    fo.slot = i;
    fo.id = image_update.tracks()[i].id;
    fo.status = image_update.tracks()[i].status;
    fo.bearing_C = f.bearing.vector();
    fo.inv_distance = f.inv_distance;
    fo.distance_m = 1.0 / f.inv_distance;
    fo.inv_distance_sigma =
        std::sqrt(std::max(0.0, s.P(s.layout.invDistance(i), s.layout.invDistance(i))));
    fo.pixel = image_update.tracks()[i].pixel;
    Eigen::Matrix2d j_pix;
    const int b = s.layout.bearing(i);
    if (image_update.camera().projectBearing(f.bearing, &j_pix)) {
      fo.pixel_covariance = j_pix * s.P.block<2, 2>(b, b) * j_pix.transpose();
    }
    o.features.push_back(fo);
  }
  o.health = health;
  latest = o;
  outputs.push_back(std::move(o));
}

void Odometry::setPyramidSource(PyramidSource source) {
  impl_->image_update.setPyramidSource(std::move(source));
}
void Odometry::setRadarScanObserver(RadarScanObserver observer) {
  impl_->radar_observer = std::move(observer);
}
std::vector<EstimatorOutput> Odometry::takeOutputs() {
  std::vector<EstimatorOutput> out;
  out.swap(impl_->outputs);
  return out;
}
const std::optional<EstimatorOutput>& Odometry::latest() const { return impl_->latest; }
const Health& Odometry::health() const { return impl_->health; }
const OdometryConfig& Odometry::config() const { return impl_->cfg; }
const Filter& Odometry::filter() const { return impl_->filter; }
Filter& Odometry::filter() { return impl_->filter; }
const std::vector<FeatureTrack>& Odometry::tracks() const { return impl_->image_update.tracks(); }
const radar::RadarFusion& Odometry::radarUpdate() const { return impl_->radar_update; }
bool Odometry::initialized() const { return impl_->filter.initialized(); }

}  // namespace rvio::estimator
