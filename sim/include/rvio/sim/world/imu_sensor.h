// The IMU on the lockstep clock: ideal readings from the truth of every physics step, averaged per
// period (sensors::ImuSubstepAverager), then sensors::ImuNoiseModel. Samples at k / rate_hz.
#pragma once

#include <functional>

#include "rvio/sensors/imu/imu_model.h"
#include "rvio/sim/world/clock.h"

namespace rvio::sim {

/// One IMU output with what produced it (for ground-truth files and tests).
struct ImuOutput {
  ImuSample measured;               ///< what the estimator gets
  sensors::ImuReading ideal;        ///< noise- and bias-free reading of the same period
  Eigen::Vector3d accelerometer_bias = Eigen::Vector3d::Zero();  ///< b_a[k]
  Eigen::Vector3d gyroscope_bias = Eigen::Vector3d::Zero();      ///< b_g[k]
};

class ImuSensor : public PeriodicSensor {
 public:
  using Sink = std::function<void(const ImuOutput&)>;
  /// Throws std::invalid_argument if 1e9 / rate_hz is not a whole number of nanoseconds.
  ImuSensor(const sensors::ImuParams& params, uint64_t seed, Sink sink);
  void onPhysicsStep(const WorldSnapshot& snapshot) override;

 protected:
  void measure(const WorldSnapshot& snapshot, uint64_t index) override;

 private:
  sensors::ImuParams params_;
  sensors::ImuSubstepAverager averager_;
  sensors::ImuNoiseModel noise_;
  Sink sink_;
};

/// The sample period of a rate in ns; throws std::invalid_argument naming `what` if the period is
/// not a whole number of nanoseconds.
TimeNs ratePeriodNs(double rate_hz, const std::string& what);

/// Calls `sink` with the body truth at k / rate_hz (e.g. ground truth at the IMU stamps).
class TruthRecorder : public PeriodicSensor {
 public:
  using Sink = std::function<void(const BodyTruth&)>;
  TruthRecorder(double rate_hz, Sink sink);

 protected:
  void measure(const WorldSnapshot& snapshot, uint64_t index) override { sink_(snapshot.truth); }

 private:
  Sink sink_;
};

}  // namespace rvio::sim
