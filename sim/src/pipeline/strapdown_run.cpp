#include <Eigen/Geometry>

#include "rvio/sim/pipeline/configuration_run.h"

namespace rvio::sim {
namespace {

// g_I = (0, 0, -9.81); f_B = R_IB^T (a_I - g_I) (conventions.h).
constexpr double kGravity = 9.81;
constexpr TimeNs kLevellingNs = 1'000'000'000;

class StrapdownRun : public ConfigurationRun {
 public:
  void onImu(const ImuSample& m) override {
    if (!levelled_) {
      if (samples_.empty() || m.t_ns - samples_.front().t_ns < kLevellingNs) {
        samples_.push_back(m);
        return;
      }
      level();
    }
    const double dt = nsToSeconds(m.t_ns - last_.t_ns);
    if (dt <= 0) return;  // a repeated stamp carries no time
    const Eigen::Vector3d w = 0.5 * (last_.gyr_B + m.gyr_B);
    const Eigen::Vector3d f = 0.5 * (last_.acc_B + m.acc_B);
    const Eigen::Quaterniond q_mid = q_IB_ * expQ(0.5 * w * dt);
    const Eigen::Vector3d a_I = q_mid * f + Eigen::Vector3d(0, 0, -kGravity);
    p_ += v_ * dt + 0.5 * a_I * dt * dt;
    v_ += a_I * dt;
    q_IB_ = (q_IB_ * expQ(w * dt)).normalized();
    last_ = m;
    emit(m.t_ns);
  }
  void onImage(const Image&) override {}
  void onRadar(const RadarScan&) override {}
  eval::ConfigurationOutput output() const override {
    eval::ConfigurationOutput out;
    out.name = "imu";
    out.estimate = poses_;
    return out;
  }

 private:
  static Eigen::Quaterniond expQ(const Eigen::Vector3d& phi) {
    const double a = phi.norm();
    if (a < 1e-12) return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(Eigen::AngleAxisd(a, phi / a));
  }
  // At rest f_B = R_IB^T (0, 0, g): the tilt that maps the mean f_B onto +z of I.
  void level() {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (const ImuSample& s : samples_) f += s.acc_B;
    q_IB_ = Eigen::Quaterniond::FromTwoVectors(f, Eigen::Vector3d::UnitZ());
    levelled_ = true;
    last_ = samples_.front();
    emit(last_.t_ns);
    std::vector<ImuSample> rest(samples_.begin() + 1, samples_.end());
    samples_.clear();
    for (const ImuSample& s : rest) onImu(s);
  }
  void emit(TimeNs t) {
    eval::StampedPose pose;
    pose.t_ns = t;
    pose.p_IB_I = p_;
    pose.q_IB = q_IB_;
    poses_.push_back(pose);
  }

  bool levelled_ = false;
  std::vector<ImuSample> samples_;
  ImuSample last_;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_IB_ = Eigen::Quaterniond::Identity();
  eval::Trajectory poses_;
};

}  // namespace

std::unique_ptr<ConfigurationRun> makeStrapdownRun() { return std::make_unique<StrapdownRun>(); }

}  // namespace rvio::sim
