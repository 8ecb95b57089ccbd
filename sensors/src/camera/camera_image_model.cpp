#include "rvio/sensors/camera/camera_image_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rvio::sensors {

cv::Mat toRadiance(const cv::Mat& gray8) {
  if (gray8.type() != CV_8UC1) throw std::invalid_argument("toRadiance: expected a CV_8UC1 image");
  cv::Mat r;
  gray8.convertTo(r, CV_32F, 1.0 / 255.0);
  return r;
}

cv::Mat rayLengthFactors(const PinholeIntrinsics& k) {
  cv::Mat f(k.height, k.width, CV_32FC1);
  for (int v = 0; v < k.height; ++v) {
    float* row = f.ptr<float>(v);
    const double y = (v - k.cy) / k.fy;
    for (int u = 0; u < k.width; ++u) {
      const double x = (u - k.cx) / k.fx;
      row[u] = static_cast<float>(std::sqrt(1.0 + x * x + y * y));
    }
  }
  return f;
}

cv::Mat rangeFromDepth(const cv::Mat& depth_z_m, const PinholeIntrinsics& k) {
  if (depth_z_m.type() != CV_32FC1 || depth_z_m.rows != k.height || depth_z_m.cols != k.width) {
    throw std::invalid_argument("rangeFromDepth: expected a CV_32FC1 depth of the image's size");
  }
  return depth_z_m.mul(rayLengthFactors(k));
}

void fillSky(cv::Mat& radiance, const cv::Mat& range_m, double level) {
  if (radiance.type() != CV_32FC1 || range_m.type() != CV_32FC1 ||
      radiance.size() != range_m.size()) {
    throw std::invalid_argument("fillSky: radiance and range must be CV_32FC1 of one size");
  }
  const float sky = static_cast<float>(level);
  for (int v = 0; v < radiance.rows; ++v) {
    float* r = radiance.ptr<float>(v);
    const float* d = range_m.ptr<float>(v);
    for (int u = 0; u < radiance.cols; ++u) {
      if (!std::isfinite(d[u])) r[u] = sky;
    }
  }
}

void applyDepthFog(cv::Mat& radiance, const cv::Mat& range_m, const FogSettings& fog) {
  if (!fog.enabled()) return;
  if (radiance.type() != CV_32FC1 || range_m.type() != CV_32FC1 ||
      radiance.size() != range_m.size()) {
    throw std::invalid_argument("applyDepthFog: radiance and range must be CV_32FC1 of one size");
  }
  const float beta = static_cast<float>(fog.beta());
  const float a = static_cast<float>(fog.airlight);
  for (int v = 0; v < radiance.rows; ++v) {
    float* r = radiance.ptr<float>(v);
    const float* d = range_m.ptr<float>(v);
    for (int u = 0; u < radiance.cols; ++u) {
      const float t = std::isfinite(d[u]) ? std::exp(-beta * d[u]) : 0.0f;  // transmission
      r[u] = r[u] * t + a * (1.0f - t);
    }
  }
}

cv::Mat averageFrames(const std::vector<cv::Mat>& radiances) {
  if (radiances.empty()) throw std::invalid_argument("averageFrames: no frames");
  cv::Mat sum = radiances.front().clone();
  for (size_t i = 1; i < radiances.size(); ++i) sum += radiances[i];
  if (radiances.size() > 1) sum *= 1.0 / static_cast<double>(radiances.size());
  return sum;
}

namespace {
// zero-mean unit-variance variate from 64 random bits: the sum of four 16-bit uniforms
// (Irwin-Hall, variance 4/12) rescaled; tails end at ±3.46σ, plenty for pixel noise
inline float irwinHall4(uint64_t bits) {
  const float s = static_cast<float>((bits & 0xffff) + ((bits >> 16) & 0xffff) +
                                     ((bits >> 32) & 0xffff) + (bits >> 48) + 2) *
                  (1.0f / 65536.0f);
  return (s - 2.0f) * 1.7320508f;
}
}  // namespace

cv::Mat exposeImage(const cv::Mat& radiance, const ExposureSettings& e, const RandomStream& rng,
                    uint64_t frame_index) {
  if (radiance.type() != CV_32FC1) throw std::invalid_argument("exposeImage: expected CV_32FC1");
  const float e_per_unit = static_cast<float>(e.electronsPerUnit());
  const float well = static_cast<float>(e.full_well_e);
  const float dn_per_e = static_cast<float>(e.dnPerElectron());
  const float read_var = static_cast<float>(e.read_noise_e * e.read_noise_e);
  const float black = static_cast<float>(e.black_level_dn);
  const uint64_t frame_key = mix64(rng.key() ^ mix64(frame_index));
  cv::Mat out(radiance.size(), CV_8UC1);
  for (int v = 0; v < radiance.rows; ++v) {
    const float* r = radiance.ptr<float>(v);
    uint8_t* o = out.ptr<uint8_t>(v);
    const uint64_t row_base = static_cast<uint64_t>(v) * static_cast<uint64_t>(radiance.cols);
    for (int u = 0; u < radiance.cols; ++u) {
      const float electrons = std::min(std::max(r[u], 0.0f) * e_per_unit, well);
      float signal = electrons;
      if (e.noise) {
        signal += std::sqrt(electrons + read_var) * irwinHall4(mix64(frame_key + row_base + u));
      }
      const float dn = black + dn_per_e * signal;
      o[u] = static_cast<uint8_t>(std::lround(std::clamp(dn, 0.0f, 255.0f)));
    }
  }
  return out;
}

}  // namespace rvio::sensors
