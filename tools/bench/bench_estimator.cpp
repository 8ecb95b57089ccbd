// Benchmark of the estimator per camera frame at 720×540: the whole addImage call (propagation,
// pyramid, per-feature IEKF image updates, feature management and output) for 10, 25 and 50
// feature slots. The camera rotates in front of a textured far scene (each frame is a homography
// of one big texture), with the matching IMU readings at 200 Hz. Prints mean and p99 of thread
// CPU time (the machine is shared, wall time would include preemption). Build Release.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "rvio/core/conventions.h"
#include "rvio/estimator/odometry.h"

using namespace rvio::estimator;

namespace {

double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

cv::Mat bigTexture() {
  cv::Mat coarse(2400, 3200, CV_32F), fine(2400, 3200, CV_32F);
  cv::RNG rng(1234);
  rng.fill(coarse, cv::RNG::UNIFORM, 0.0, 1.0);
  rng.fill(fine, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(coarse, coarse, cv::Size(), 6.0);
  cv::GaussianBlur(fine, fine, cv::Size(), 1.5);
  cv::Mat sum = coarse + 0.5 * fine;
  cv::normalize(sum, sum, 0, 255, cv::NORM_MINMAX);
  cv::Mat out;
  sum.convertTo(out, CV_8U);
  return out;
}

struct Result {
  double mean = 0, p99 = 0, tracked = 0;
};

Result run(int features, const cv::Mat& texture) {
  EstimatorConfig cfg;
  cfg.filter.max_features = features;
  Eigen::Matrix3d r_bc;
  r_bc << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  cfg.filter.camera.q_BS = Quat(r_bc);
  Odometry est(OdometryConfig::preset("vio", cfg));
  const rvio::PinholeIntrinsics& k = cfg.camera;
  Eigen::Matrix3d kmat;
  kmat << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
  Eigen::Matrix3d kbase = kmat;
  kbase(0, 2) = texture.cols / 2.0;
  kbase(1, 2) = texture.rows / 2.0;
  // Yaw and pitch oscillations of the body; position fixed.
  auto theta = [](double t) { return Vec3(0.0, 0.15 * std::sin(0.9 * t), 0.5 * std::sin(0.6 * t)); };
  auto theta_dot = [](double t) {
    return Vec3(0.0, 0.135 * std::cos(0.9 * t), 0.3 * std::cos(0.6 * t));
  };
  std::vector<double> ms;
  double tracked = 0;
  const int frames = 300;
  for (int f = 1; f <= frames; ++f) {
    for (int s = (f - 1) * 10 + 1; s <= f * 10; ++s) {
      const double t = s * 0.005;
      rvio::ImuSample imu;
      imu.t_ns = rvio::secondsToNs(t);
      const Quat q = expQuat(theta(t));
      imu.gyr_B = rightJacobian(theta(t)) * theta_dot(t);
      imu.acc_B = q.conjugate() * Vec3(0, 0, rvio::kGravity);
      est.addImu(imu);
    }
    const double t = f * 0.05;
    const Eigen::Matrix3d r_c0c =
        (cfg.filter.camera.q_BS.conjugate() * expQuat(theta(t)) * cfg.filter.camera.q_BS)
            .toRotationMatrix();
    const Eigen::Matrix3d h = kbase * r_c0c * kmat.inverse();  // current pixel -> texture pixel
    cv::Mat hm(3, 3, CV_64F);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) hm.at<double>(i, j) = h(i, j);
    cv::Mat img;
    cv::warpPerspective(texture, img, hm, cv::Size(k.width, k.height),
                        cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
    const double t0 = cpuMs();
    est.addImage(rvio::Image{rvio::secondsToNs(t), img});
    const double t1 = cpuMs();
    if (f > 20) {  // after the warm-up (features detected, covariances settled)
      ms.push_back(t1 - t0);
      tracked += est.health().features_tracked;
    }
  }
  Result r;
  for (double v : ms) r.mean += v;
  r.mean /= ms.size();
  std::sort(ms.begin(), ms.end());
  r.p99 = ms[static_cast<size_t>(0.99 * (ms.size() - 1))];
  r.tracked = tracked / ms.size();
  return r;
}

}  // namespace

int main() {
  const cv::Mat texture = bigTexture();
  std::printf("estimator per camera frame, 720x540, thread CPU time (target: mean <= 5 ms at 25)\n");
  std::printf("%8s %10s %10s %14s\n", "features", "mean ms", "p99 ms", "mean tracked");
  for (int n : {10, 25, 50}) {
    const Result r = run(n, texture);
    std::printf("%8d %10.3f %10.3f %14.1f\n", n, r.mean, r.p99, r.tracked);
  }
  return 0;
}
