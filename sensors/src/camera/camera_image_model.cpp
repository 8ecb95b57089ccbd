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
  const float a = static_cast<float>(fog.airlight.value_or(0.0));
  for (int v = 0; v < radiance.rows; ++v) {
    float* r = radiance.ptr<float>(v);
    const float* d = range_m.ptr<float>(v);
    for (int u = 0; u < radiance.cols; ++u) {
      const float t = std::isfinite(d[u]) ? std::exp(-beta * d[u]) : 0.0f;  // transmission
      r[u] = r[u] * t + a * (1.0f - t);
    }
  }
}

double horizonRadiance(const FogIllumination& light) {
  return light.uniform + 0.25 * light.directional + 0.5 * light.sky;
}

namespace {
constexpr int kSubsteps = 8;  // midpoint sub-steps per table step
}

double glowSpotFactor(const OnboardLightSettings& onboard, double psi_rad) {
  const double cutoff = onboard.cutoff_deg * M_PI / 180.0;
  if (psi_rad >= cutoff) return 0.0;
  // smoothstep over the outer fifth of the cone
  const double x = std::min(1.0, (cutoff - psi_rad) / (kGlowEdge * cutoff));
  return std::pow(std::cos(psi_rad), onboard.exponent) * x * x * (3.0 - 2.0 * x);
}

FogScattering::FogScattering(const FogSettings& fog, const OnboardLightSettings& onboard,
                             const PinholeIntrinsics& k)
    : beta_(fog.beta()) {
  if (!onboard.enabled || onboard.intensity <= 0.0) return;
  // the spot factor of each pixel: cos ψ = 1 / sqrt(1 + x² + y²) along its ray
  const cv::Mat factors = rayLengthFactors(k);
  glow_scale_.create(k.height, k.width, CV_32FC1);
  for (int v = 0; v < k.height; ++v) {
    const float* f = factors.ptr<float>(v);
    float* g = glow_scale_.ptr<float>(v);
    for (int u = 0; u < k.width; ++u) {
      const double spot = glowSpotFactor(onboard, std::acos(std::min(1.0, 1.0 / f[u])));
      g[u] = static_cast<float>(0.25 * beta_ * onboard.intensity * spot);
    }
  }
  // ∫ e^{-2βs} / (a0 + a2 s²) ds, tabulated until e^{-2βs} < 1e-7
  const double a0 = OnboardLightSettings::kAttenuationConstant, a2 = onboard.attenuation_quadratic;
  const double s_max = 8.0 / beta_;
  ds_ = std::min(0.01, s_max / 1024.0);
  const size_t n = static_cast<size_t>(std::ceil(s_max / ds_)) + 1;
  integral_.resize(n);
  double sum = 0.0;
  integral_[0] = 0.0f;
  const double h = ds_ / kSubsteps;
  for (size_t i = 1; i < n; ++i) {
    for (int j = 0; j < kSubsteps; ++j) {
      const double s = (i - 1) * ds_ + (j + 0.5) * h;
      sum += h * std::exp(-2.0 * beta_ * s) / (a0 + a2 * s * s);
    }
    integral_[i] = static_cast<float>(sum);
  }
}

double FogScattering::glowIntegral(double range_m) const {
  if (integral_.empty()) return 0.0;
  const double x = range_m / ds_;
  if (!(x < static_cast<double>(integral_.size() - 1))) return integral_.back();  // also +inf
  const size_t i = static_cast<size_t>(x);
  const double w = x - static_cast<double>(i);
  return (1.0 - w) * integral_[i] + w * integral_[i + 1];
}

double FogScattering::glow(int u, int v, double range_m) const {
  if (!hasGlow()) return 0.0;
  return glow_scale_.at<float>(v, u) * glowIntegral(range_m);
}

void FogScattering::apply(cv::Mat& radiance, const cv::Mat& range_m,
                          double horizon_radiance) const {
  if (radiance.type() != CV_32FC1 || range_m.type() != CV_32FC1 ||
      radiance.size() != range_m.size() ||
      (hasGlow() && radiance.size() != glow_scale_.size())) {
    throw std::invalid_argument(
        "FogScattering: radiance and range must be CV_32FC1 of the image's size");
  }
  const float beta = static_cast<float>(beta_);
  const float a = static_cast<float>(horizon_radiance);
  const float inv_ds = static_cast<float>(1.0 / ds_);
  const float last = integral_.empty() ? 0.0f : static_cast<float>(integral_.size() - 1);
  for (int v = 0; v < radiance.rows; ++v) {
    float* r = radiance.ptr<float>(v);
    const float* d = range_m.ptr<float>(v);
    const float* g = hasGlow() ? glow_scale_.ptr<float>(v) : nullptr;
    for (int u = 0; u < radiance.cols; ++u) {
      const float t = std::isfinite(d[u]) ? std::exp(-beta * d[u]) : 0.0f;  // transmission
      float out = r[u] * t + a * (1.0f - t);
      if (g && g[u] > 0.0f) {
        const float x = std::min(d[u] * inv_ds, last);  // +inf -> the whole ray
        const size_t i = static_cast<size_t>(x);
        const float w = x - static_cast<float>(i);
        const float f = i + 1 < integral_.size()
                            ? (1.0f - w) * integral_[i] + w * integral_[i + 1]
                            : integral_.back();
        out += g[u] * f;
      }
      r[u] = out;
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
