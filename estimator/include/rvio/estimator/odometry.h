// The odometry a user builds: one of the paper's four configurations (odometry_config.h: rio,
// vio, radvio, rrxio) fed timestamped messages, giving a state estimate at every update.
//
//   rvio::estimator::Odometry odo(rvio::estimator::OdometryConfig::preset("radvio"));
//   odo.addImu(sample);  odo.addImage(image);  odo.addRadar(scan);   // no global state
//   for (const EstimatorOutput& out : odo.takeOutputs()) { ... }
//
// It owns the filter (filter.h: state, IMU propagation, IEKF update), the image update
// (update/frame_update.h) and the radar update (radar/radar_fusion.h: per-point Doppler or one
// ego velocity; none for vio). Messages are buffered and processed in time order once the IMU
// covers them: an image at its stamp, a scan at its mid-chirp time. The first IMU sample sets the
// attitude by gravity alignment (yaw 0, p = 0, v = 0); earlier images and scans are dropped.
// Every rejected input is counted in Health, never thrown. With no measurement pending the state
// is propagated on the IMU alone in steps of imu_only_step_s, max_measurement_latency_s behind the
// newest IMU sample. Divergence (non-finite state or covariance, speed, position or covariance
// above the health limits): the last good estimate is kept, health.diverged set, updates stop.
// docs/estimator.md.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rvio/estimator/filter.h"
#include "rvio/estimator/odometry_config.h"
#include "rvio/estimator/update/frame_update.h"

namespace rvio::estimator {

struct Health {
  // Inputs rejected (cumulative).
  int64_t imu_nonfinite = 0;
  int64_t imu_duplicate = 0;     ///< same stamp as the previous sample
  int64_t imu_out_of_order = 0;  ///< older than the previous sample
  int64_t images_empty = 0;      ///< empty or not CV_8UC1
  int64_t images_wrong_size = 0;
  int64_t images_black = 0;      ///< (nearly) uniform image: max − min < 2
  int64_t images_late = 0;       ///< older than the state or duplicate stamp
  int64_t radar_invalid = 0;     ///< a non-finite point
  int64_t radar_late = 0;
  int64_t radar_ignored = 0;     ///< no radar handler installed
  int64_t before_init = 0;       ///< measurements older than the first IMU sample
  // Processed (cumulative).
  int64_t imu_samples = 0;
  int64_t images_processed = 0;
  int64_t radar_processed = 0;
  // Last image.
  int features_active = 0;
  int features_tracked = 0;
  int features_failed_alignment = 0;
  int features_failed_tracking = 0;
  int features_not_in_frame = 0;
  int features_added = 0;
  int features_removed = 0;
  // Numeric guards (cumulative).
  int64_t non_pd_repairs = 0;    ///< covariance with a negative eigenvalue, repaired
  int64_t nan_guard_trips = 0;   ///< a non-finite state/covariance (→ diverged)
  bool diverged = false;
  std::string diverged_reason;
};

struct FeatureOutput {
  int slot = 0;
  int64_t id = -1;
  vision::TrackStatus status = vision::TrackStatus::kTracked;
  Vec3 bearing_C = Vec3::UnitZ();
  double distance_m = 0.0;       ///< 1/ρ
  double inv_distance = 0.0;
  double inv_distance_sigma = 0.0;
  Vec2 pixel = Vec2::Zero();     ///< last predicted/updated pixel
  /// px², J_pix P_μμ J_pixᵀ of the bearing after the update (zero if it does not project).
  Eigen::Matrix2d pixel_covariance = Eigen::Matrix2d::Zero();
};

struct EstimatorOutput {
  enum class Source { kImu, kImage, kRadar };
  TimeNs t_ns = 0;
  Source source = Source::kImu;
  Quat q_IB = Quat::Identity();
  Vec3 p_IB_I = Vec3::Zero();
  Vec3 v_B = Vec3::Zero();
  Vec3 acc_bias = Vec3::Zero();
  Vec3 gyr_bias = Vec3::Zero();
  SensorExtrinsics camera;
  std::optional<SensorExtrinsics> radar;
  MatX covariance;  ///< error-state covariance (StateLayout order)
  StateLayout layout;
  std::vector<FeatureOutput> features;  ///< active slots
  Health health;
};

/// Called after every fused radar scan with its report (for logs and figures).
using RadarScanObserver = std::function<void(const RadarScan&, const radar::RadarScanReport&)>;

class Odometry {
 public:
  /// Validates the configuration (throws std::invalid_argument).
  explicit Odometry(const OdometryConfig& config);
  ~Odometry();
  Odometry(Odometry&&) noexcept;
  Odometry& operator=(Odometry&&) noexcept;

  /// Each returns false when the message is rejected (and counted in health()).
  bool addImu(const ImuSample& sample);
  bool addImage(const Image& image);
  bool addRadar(const RadarScan& scan);

  /// A pyramid cache shared by odometries fed the same images (the estimates stay the same).
  void setPyramidSource(PyramidSource source);
  void setRadarScanObserver(RadarScanObserver observer);

  /// Outputs produced since the last call, oldest first.
  std::vector<EstimatorOutput> takeOutputs();
  /// The newest output (nullopt before the first).
  const std::optional<EstimatorOutput>& latest() const;
  const Health& health() const;
  const OdometryConfig& config() const;
  const Filter& filter() const;
  /// The filter itself, for tests and tools that inspect or perturb the state between messages.
  Filter& filter();
  const std::vector<FeatureTrack>& tracks() const;
  const radar::RadarFusion& radarUpdate() const;
  bool initialized() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rvio::estimator
