#include "rvio/estimator/filter.h"

#include "rvio/estimator/propagation/propagation_model.h"

namespace rvio::estimator {

namespace {
using L = StateLayout;
}

Filter::Filter(const FilterConfig& config)
    : config_(config), state_(StateLayout(config.max_features, config.radar_block)) {
  state_.camera = config.camera;
  state_.radar = config.radar;
}

Mat3 initialAttitudeCovariance(const Quat& q_IB, const InitialCovariance& c) {
  const Vec3 up_B = q_IB.conjugate() * Vec3::UnitZ();  // the heading axis in the error's frame
  const Mat3 heading = up_B * up_B.transpose();
  return c.att * (Mat3::Identity() - heading) + c.yaw * heading;
}

void Filter::initialize(TimeNs t_ns, const Vec3& acc_B) {
  state_ = FilterState(state_.layout);
  state_.camera = config_.camera;
  state_.radar = config_.radar;
  state_.t_ns = t_ns;
  state_.nav.q_IB = rotationBetween(acc_B.normalized(), Vec3::UnitZ());
  const InitialCovariance& c = config_.init;
  auto setDiag = [&](int at, double var) { state_.P.diagonal().segment<3>(at).setConstant(var); };
  setDiag(L::kPos, c.pos);
  setDiag(L::kVel, c.vel);
  state_.P.block<3, 3>(L::kAtt, L::kAtt) = initialAttitudeCovariance(state_.nav.q_IB, c);
  setDiag(L::kAccBias, c.acc_bias);
  setDiag(L::kGyrBias, c.gyr_bias);
  if (config_.estimate_camera_extrinsics) {
    setDiag(L::kCamPos, c.cam_pos);
    setDiag(L::kCamAtt, c.cam_att);
  }
  if (state_.layout.has_radar) {
    setDiag(state_.layout.radarPos(), c.radar_pos);
    setDiag(state_.layout.radarAtt(), c.radar_att);
  }
  initialized_ = true;
}

bool Filter::propagateTo(const ImuBuffer& imu, TimeNs t_ns) {
  const TimeNs t0 = state_.t_ns;
  if (t_ns < t0 || !imu.covers(t0, t_ns)) return false;
  if (t_ns == t0) return true;
  // Covariance first, at the state of the interval start and the mean reading.
  const ImuSample mean = imu.average(t0, t_ns);
  const double total = nsToSeconds(t_ns - t0);
  propagationJacobians(state_, mean.acc_B, mean.gyr_B, total, f_, g_);
  const VecX psd = noiseDensities(state_, config_.noise, config_.estimate_camera_extrinsics);
  propagateCovariance(state_, f_, g_, psd, total);
  for (int i = 0; i < state_.layout.num_features; ++i) {
    FeatureState& f = state_.features[i];
    const int b = state_.layout.bearing(i);
    if (f.active) f.warp = (f_.block<2, 2>(b, b) * f.warp).eval();
  }
  // Mean, step by step.
  TimeNs prev = t0;
  for (TimeNs t : imu.stepEnds(t0, t_ns)) {
    const ImuSample mid = imu.interpolate(prev + (t - prev) / 2);
    propagateMean(state_, mid.acc_B, mid.gyr_B, nsToSeconds(t - prev));
    prev = t;
  }
  state_.t_ns = t_ns;
  return true;
}

}  // namespace rvio::estimator
