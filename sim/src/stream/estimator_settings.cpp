#include "rvio/sim/stream/estimator_settings.h"

#include <cmath>

namespace rvio::sim {

std::string checkRotationPriorError(const Eigen::Vector3d& error_deg) {
  if (!error_deg.allFinite() || !(error_deg.norm() < 180.0)) {
    return "a rotation vector [x, y, z] in degrees with finite entries and a norm below 180";
  }
  return "";
}

void readEstimatorSettings(config::MapReader& r, EstimatorSettings& out) {
  r.optional<Eigen::Vector3d>("radar_rotation_prior_error_deg",
                              out.radar_rotation_prior_error_deg,
                              checkRotationPriorError);
  r.finish();
}

void writeEstimatorSettings(YAML::Emitter& out, const EstimatorSettings& s) {
  const Eigen::Vector3d& e = s.radar_rotation_prior_error_deg;
  out << YAML::Key << "radar_rotation_prior_error_deg" << YAML::Value << YAML::Flow
      << YAML::BeginSeq << e.x() << e.y() << e.z() << YAML::EndSeq;
}

SensorExtrinsics radarPrior(const SensorExtrinsics& T_BR, const EstimatorSettings& settings) {
  const Eigen::Vector3d theta = settings.radar_rotation_prior_error_deg * (M_PI / 180.0);
  SensorExtrinsics prior = T_BR;
  if (theta.norm() > 0.0) {
    prior.q_BS =
        (T_BR.q_BS * Eigen::Quaterniond(Eigen::AngleAxisd(theta.norm(), theta.normalized())))
            .normalized();
  }
  return prior;
}

}  // namespace rvio::sim
