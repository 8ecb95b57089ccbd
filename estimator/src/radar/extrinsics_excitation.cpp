#include "rvio/estimator/radar/extrinsics_excitation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

namespace rvio::estimator::radar {

double bearingSpread(const RadarScan& scan, const RadarPointFilter& filter) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int n = 0;
  for (const RadarPoint& point : scan.points) {
    if (!filter.accepts(point)) continue;
    const Eigen::Vector3d mu = point.p_R.normalized();
    sum += mu;
    outer += mu * mu.transpose();
    ++n;
  }
  if (n < 3) return 0.0;
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d cov = outer / n - mean * mean.transpose();
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvalues();
  return std::sqrt(std::max(0.0, eig(1)));  // ascending: eig(1) is the second largest
}

bool ExtrinsicsExcitationGate::holdExtrinsics(const RadarScan& scan,
                                              const RadarPointFilter& filter) {
  if (!(config_.min_bearing_spread > 0.0)) return false;
  spreads_.push_back(bearingSpread(scan, filter));
  while (static_cast<int>(spreads_.size()) > std::max(1, config_.window_scans)) {
    spreads_.pop_front();
  }
  return medianSpread() < config_.min_bearing_spread;
}

double ExtrinsicsExcitationGate::medianSpread() const {
  if (spreads_.empty()) return 0.0;
  std::vector<double> v(spreads_.begin(), spreads_.end());
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double upper = v[mid];
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<long>(mid)));
}

}  // namespace rvio::estimator::radar
