// The estimator facade: feed timestamped messages, get a state estimate at every update.
//
//   rvio::estimator::Estimator est(config);       // no global state: any number side by side
//   est.addImu(sample);  est.addImage(image);  est.addRadar(scan);
//   for (const EstimatorOutput& out : est.takeOutputs()) { ... }
//
// Time order: messages are buffered and processed in time order once the IMU covers them.
// Initialisation: the first IMU sample sets the attitude by gravity alignment (yaw 0, p = 0,
// v = 0); earlier images/scans are dropped. Every rejected input is counted in Health, never
// thrown: out-of-order/duplicate/non-finite IMU samples; empty, wrong-type, wrong-size, black
// or late images; late or non-finite radar scans. With no measurement pending, the state is
// propagated on the IMU alone in steps of imu_only_step_s, staying max_measurement_latency_s
// behind the newest IMU sample, so images and scans may arrive that much later than the IMU.
// Divergence (non-finite state or covariance, speed/position/covariance above the health
// limits): the estimator keeps its last good estimate, sets health.diverged and stops updating.
// Radar: addRadar buffers the scan; when its mid-chirp time comes the state is propagated there
// and the radar handler (setRadarHandler) runs; without a handler the scan is counted as ignored.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rvio/estimator/estimator_config.h"
#include "rvio/estimator/features/feature_manager.h"
#include "rvio/estimator/filter.h"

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

namespace vision {
class ImagePyramid;
}

class Estimator;
/// Where the estimator takes an image's pyramid from instead of building its own: one pyramid
/// (and its FAST corners) per image shared by the estimators fed the same stream. Called with the
/// image being processed and vision.pyramid_levels. The result is used only if it has that many
/// levels and its level 0 is the image's own pixel buffer (else, or if null, the estimator builds
/// its own), so it must be that image's pyramid; the estimates are the same either way.
using PyramidSource =
    std::function<std::shared_ptr<const vision::ImagePyramid>(const Image& image, int levels)>;

/// Runs the radar update of one scan at its mid-chirp time (the state is already there).
/// Returns false if the scan was not used.
using RadarHandler = std::function<bool(Filter& filter, const ImuBuffer& imu,
                                        const RadarScan& scan, Health& health)>;

class Estimator {
 public:
  /// Validates the configuration (throws std::invalid_argument).
  explicit Estimator(const EstimatorConfig& config);
  ~Estimator();
  Estimator(Estimator&&) noexcept;
  Estimator& operator=(Estimator&&) noexcept;

  /// Each returns false when the message is rejected (and counted in health()).
  bool addImu(const ImuSample& sample);
  bool addImage(const Image& image);
  bool addRadar(const RadarScan& scan);

  void setRadarHandler(RadarHandler handler);
  void setDepthInitializer(DepthInitializer initializer);
  void setPyramidSource(PyramidSource source);

  /// Outputs produced since the last call, oldest first.
  std::vector<EstimatorOutput> takeOutputs();
  /// The newest output (nullopt before the first).
  const std::optional<EstimatorOutput>& latest() const;
  const Health& health() const;
  const EstimatorConfig& config() const;
  const Filter& filter() const;
  Filter& filter();
  const std::vector<FeatureTrack>& tracks() const;
  bool initialized() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rvio::estimator
