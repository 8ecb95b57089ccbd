// The estimator facade (rvio/estimator/estimator.h) on the message stream: one Estimator per
// configuration, fed every message, its outputs collected as the configuration's trajectory.
#include "estimator_run.h"

#include "rvio/estimator/estimator.h"

namespace rvio::sim {
namespace {

class EstimatorRun : public ConfigurationRun {
 public:
  EstimatorRun(const std::string& name, const estimator::EstimatorConfig& config)
      : name_(name), estimator_(config) {}

  void onImu(const ImuSample& m) override {
    estimator_.addImu(m);
    drain();
  }
  void onImage(const Image& m) override {
    estimator_.addImage(m);
    drain();
  }
  void onRadar(const RadarScan& m) override {
    estimator_.addRadar(m);
    drain();
  }
  eval::ConfigurationOutput output() const override {
    eval::ConfigurationOutput out;
    out.name = name_;
    out.estimate = poses_;
    out.estimator_reported_divergence = estimator_.health().diverged;
    return out;
  }

 private:
  void drain() {
    for (const estimator::EstimatorOutput& o : estimator_.takeOutputs()) {
      if (!poses_.empty() && o.t_ns <= poses_.back().t_ns) continue;  // one pose per stamp
      eval::StampedPose p;
      p.t_ns = o.t_ns;
      p.p_IB_I = o.p_IB_I;
      p.q_IB = o.q_IB;
      poses_.push_back(p);
    }
  }

  std::string name_;
  estimator::Estimator estimator_;
  eval::Trajectory poses_;
};

}  // namespace

std::unique_ptr<ConfigurationRun> makeEstimatorRun(const std::string& name,
                                                   const DatasetCalibration& calibration) {
  estimator::EstimatorConfig config;
  if (calibration.camera) config.camera = *calibration.camera;
  config.filter.camera = calibration.T_BC;
  config.filter.radar = calibration.T_BR;
  config.vision.enabled = name != "rio";
  if (name != "vio") {
    throw std::runtime_error("the radar fusion of '" + name + "' is not wired to the estimator "
                             "facade in this build");
  }
  return std::make_unique<EstimatorRun>(name, config);
}

}  // namespace rvio::sim
