#include "rvio/estimator/estimator.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <opencv2/core.hpp>

#include "rvio/estimator/camera/pinhole_camera.h"
#include "rvio/estimator/vision/image_pyramid.h"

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

struct Estimator::Impl {
  EstimatorConfig cfg;
  Filter filter;
  PinholeCamera camera;
  ImuBuffer imu;
  TimeNs last_imu_t = kNever;
  TimeNs last_image_t = kNever;
  TimeNs last_radar_t = kNever;
  std::deque<Image> images;
  std::deque<RadarScan> scans;
  std::vector<FeatureTrack> tracks;
  int64_t next_feature_id = 0;
  Health health;
  std::vector<EstimatorOutput> outputs;
  std::optional<EstimatorOutput> latest;
  RadarHandler radar_handler;
  DepthInitializer depth_initializer;
  vision::ImagePyramid pyramid;  // built here unless pyramid_source gives the image's own
  PyramidSource pyramid_source;

  explicit Impl(const EstimatorConfig& c)
      : cfg(c), filter(c.filter), camera(c.camera), tracks(c.filter.max_features) {}

  void process();
  void processImage(const Image& image);
  void processRadar(const RadarScan& scan);
  bool guard();
  void emit(EstimatorOutput::Source source);
  void diverge(const std::string& reason);
};

Estimator::Estimator(const EstimatorConfig& config) {
  config.validate();
  impl_ = std::make_unique<Impl>(config);
}
Estimator::~Estimator() = default;
Estimator::Estimator(Estimator&&) noexcept = default;
Estimator& Estimator::operator=(Estimator&&) noexcept = default;

bool Estimator::addImu(const ImuSample& s) {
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

bool Estimator::addImage(const Image& image) {
  Impl& m = *impl_;
  if (image.gray.empty() || image.gray.type() != CV_8UC1) {
    ++m.health.images_empty;
    return false;
  }
  if (image.gray.cols != m.cfg.camera.width || image.gray.rows != m.cfg.camera.height) {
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

bool Estimator::addRadar(const RadarScan& scan) {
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

void Estimator::Impl::process() {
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
    const TimeNs step = secondsToNs(cfg.imu_only_step_s);
    const TimeNs lag = secondsToNs(cfg.max_measurement_latency_s);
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

void Estimator::Impl::processImage(const Image& image) {
  ++health.images_processed;
  if (!cfg.vision.enabled || cfg.filter.max_features == 0) return;
  const int levels = cfg.vision.pyramid_levels;
  const std::shared_ptr<const vision::ImagePyramid> shared =
      pyramid_source ? pyramid_source(image, levels) : nullptr;
  const bool use_shared = shared && shared->numLevels() == levels &&
                          shared->level(0).data == image.gray.data &&
                          shared->level(0).size() == image.gray.size();
  if (!use_shared) pyramid.build(image.gray, levels);
  const vision::ImagePyramid& pyr = use_shared ? *shared : pyramid;
  FilterState& x = filter.state();
  const ImageUpdateCounts c = updateImage(x, tracks, pyr, camera, cfg.vision);
  const FeatureManagementCounts mc = manageFeatures(x, tracks, pyr, camera, cfg.vision,
                                                    image.t_ns, next_feature_id,
                                                    depth_initializer);
  health.features_tracked = c.tracked;
  health.features_failed_alignment = c.failed_alignment;
  health.features_failed_tracking = c.failed_tracking;
  health.features_not_in_frame = c.not_in_frame;
  health.features_added = mc.added;
  health.features_removed = mc.removed;
  health.features_active = x.activeFeatureCount();
}

void Estimator::Impl::processRadar(const RadarScan& scan) {
  if (!radar_handler) {
    ++health.radar_ignored;
    return;
  }
  if (radar_handler(filter, imu, scan, health)) ++health.radar_processed;
}

void Estimator::Impl::diverge(const std::string& reason) {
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

bool Estimator::Impl::guard() {
  FilterState& s = filter.state();
  if (!finiteState(s)) {
    ++health.nan_guard_trips;
    diverge("non-finite state or covariance");
    return false;
  }
  if (s.nav.v_B.norm() > cfg.health.max_speed_mps) {
    diverge("speed above health.max_speed_mps");
    return false;
  }
  if (s.nav.p_IB_I.norm() > cfg.health.max_position_m) {
    diverge("position above health.max_position_m");
    return false;
  }
  if (s.P.diagonal().maxCoeff() > cfg.health.max_covariance) {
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

void Estimator::Impl::emit(EstimatorOutput::Source source) {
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
    fo.id = tracks[i].id;
    fo.status = tracks[i].status;
    fo.bearing_C = f.bearing.vector();
    fo.inv_distance = f.inv_distance;
    fo.distance_m = 1.0 / f.inv_distance;
    fo.inv_distance_sigma =
        std::sqrt(std::max(0.0, s.P(s.layout.invDistance(i), s.layout.invDistance(i))));
    fo.pixel = tracks[i].pixel;
    Eigen::Matrix2d j_pix;
    const int b = s.layout.bearing(i);
    if (camera.projectBearing(f.bearing, &j_pix)) {
      fo.pixel_covariance = j_pix * s.P.block<2, 2>(b, b) * j_pix.transpose();
    }
    o.features.push_back(fo);
  }
  o.health = health;
  latest = o;
  outputs.push_back(std::move(o));
}

void Estimator::setRadarHandler(RadarHandler handler) { impl_->radar_handler = std::move(handler); }
void Estimator::setDepthInitializer(DepthInitializer initializer) {
  impl_->depth_initializer = std::move(initializer);
}
void Estimator::setPyramidSource(PyramidSource source) {
  impl_->pyramid_source = std::move(source);
}
std::vector<EstimatorOutput> Estimator::takeOutputs() {
  std::vector<EstimatorOutput> out;
  out.swap(impl_->outputs);
  return out;
}
const std::optional<EstimatorOutput>& Estimator::latest() const { return impl_->latest; }
const Health& Estimator::health() const { return impl_->health; }
const EstimatorConfig& Estimator::config() const { return impl_->cfg; }
const Filter& Estimator::filter() const { return impl_->filter; }
Filter& Estimator::filter() { return impl_->filter; }
const std::vector<FeatureTrack>& Estimator::tracks() const { return impl_->tracks; }
bool Estimator::initialized() const { return impl_->filter.initialized(); }

}  // namespace rvio::estimator
