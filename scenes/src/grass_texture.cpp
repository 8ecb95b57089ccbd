#include "rvio/scenes/grass_texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "scene_xml_builder.h"

namespace rvio::scenes {
namespace {

/// Value noise of one octave: random lattice values every `cell` texels, periodic over `size`,
/// smoothstep-interpolated. Values in [-1, 1].
class Octave {
 public:
  Octave(SceneRandom& rng, int size, int cell) : n_(size / cell), cell_(cell) {
    values_.resize(static_cast<size_t>(n_) * n_);
    for (double& v : values_) v = rng.uniform(-1.0, 1.0);
  }
  double at(int x, int y) const {
    const double fx = static_cast<double>(x) / cell_, fy = static_cast<double>(y) / cell_;
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const double tx = smooth(fx - x0), ty = smooth(fy - y0);
    const double a = lattice(x0, y0), b = lattice(x0 + 1, y0);
    const double c = lattice(x0, y0 + 1), d = lattice(x0 + 1, y0 + 1);
    return (a + (b - a) * tx) * (1 - ty) + (c + (d - c) * tx) * ty;
  }

 private:
  static double smooth(double t) { return t * t * (3 - 2 * t); }
  double lattice(int i, int j) const { return values_[(j % n_) * n_ + (i % n_)]; }
  int n_, cell_;
  std::vector<double> values_;
};

uint8_t toByte(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(255.0 * v), 0L, 255L));
}

}  // namespace

TextureImage grassTexture(uint64_t seed, int size_px) {
  if (size_px < 64 || (size_px & (size_px - 1)) != 0) {
    throw std::invalid_argument("grassTexture: size_px must be a power of two >= 64");
  }
  SceneRandom rng(seed * 7919 + 17);
  std::vector<Octave> octaves;
  std::vector<double> amplitude;
  for (int cell = size_px / 2; cell >= 2; cell /= 2) {
    octaves.emplace_back(rng, size_px, cell);
    amplitude.push_back(std::pow(static_cast<double>(cell) / size_px, 0.2));
  }
  double total = 0;
  for (double a : amplitude) total += a;
  const Octave soil(rng, size_px, size_px / 8);
  const double grass[3] = {0.30, 0.45, 0.18}, pale[3] = {0.55, 0.62, 0.30};
  const double dirt[3] = {0.42, 0.34, 0.22};

  // tufts: discs of 4-20 cm, darker or paler than their surroundings (wrapping round the tile)
  std::vector<double> tuft(static_cast<size_t>(size_px) * size_px, 1.0);
  const int tufts = size_px * size_px / 170;
  for (int k = 0; k < tufts; ++k) {
    const int cx = rng.index(size_px), cy = rng.index(size_px);
    const double r = rng.uniform(2.0, 10.0), f = rng.uniform(0.55, 1.45);
    const int ri = static_cast<int>(std::ceil(r));
    for (int dy = -ri; dy <= ri; ++dy) {
      for (int dx = -ri; dx <= ri; ++dx) {
        if (dx * dx + dy * dy > r * r) continue;
        const int x = (cx + dx + size_px) % size_px, y = (cy + dy + size_px) % size_px;
        tuft[static_cast<size_t>(y) * size_px + x] = f;
      }
    }
  }

  TextureImage image;
  image.width = image.height = size_px;
  image.rgb.resize(static_cast<size_t>(size_px) * size_px * 3);
  for (int y = 0; y < size_px; ++y) {
    for (int x = 0; x < size_px; ++x) {
      double n = 0;
      for (size_t k = 0; k < octaves.size(); ++k) n += amplitude[k] * octaves[k].at(x, y);
      n /= total;                                    // about ±0.4
      const double blade = rng.uniform(-0.10, 0.10);  // per-texel speckle
      const double shade = std::clamp(
          (1.0 + 0.9 * n + blade) * tuft[static_cast<size_t>(y) * size_px + x], 0.3, 1.9);
      const double paleness = std::clamp(0.5 + 1.5 * n, 0.0, 1.0);
      const double s = soil.at(x, y);
      const double soil_mix = std::clamp((s - 0.45) * 4.0, 0.0, 0.85);
      uint8_t* out = &image.rgb[(static_cast<size_t>(y) * size_px + x) * 3];
      for (int c = 0; c < 3; ++c) {
        const double g = grass[c] + (pale[c] - grass[c]) * paleness;
        out[c] = toByte(shade * (g + (dirt[c] - g) * soil_mix) * 0.8);
      }
    }
  }
  return image;
}

}  // namespace rvio::scenes
