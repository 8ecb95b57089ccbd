// Small helpers shared by the generators: formatted MJCF elements and seeded random draws.
#pragma once

#include <cstdint>
#include <random>
#include <sstream>
#include <string>

#include "rvio/scenes/scene.h"

namespace rvio::scenes {

/// Deterministic draws from a scene seed (std::mt19937_64 is specified bit for bit by the
/// standard; the distributions are not, so only the raw engine is used).
class SceneRandom {
 public:
  explicit SceneRandom(uint64_t seed) : engine_(seed ^ 0x5eed5eed5eedULL) {}
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
  }
  /// Uniform integer in [0, n).
  int index(int n) { return static_cast<int>(uniform(0.0, static_cast<double>(n))); }

 private:
  std::mt19937_64 engine_;
};

/// Accumulates one scene's MJCF text.
class SceneXmlBuilder {
 public:
  /// A 2-D or cube texture from MuJoCo's builtins with random marks, and a material using it.
  /// `rgb1`/`rgb2`/`mark` are "r g b" strings; `random` is the fraction of marked texels.
  void texturedMaterial(const std::string& name, const std::string& type,
                        const std::string& builtin, const std::string& rgb1,
                        const std::string& rgb2, const std::string& mark, double random,
                        int size_px, const std::string& texrepeat, bool texuniform = false);
  /// A procedural 2-D texture (declared as a flat builtin of its size, its texels carried in
  /// SceneXml::textures) and a material using it, repeated `texrepeat` ("u v") over the geom.
  void proceduralMaterial(const std::string& name, TextureImage image,
                          const std::string& texrepeat);
  /// A plain material of one colour.
  void plainMaterial(const std::string& name, const std::string& rgba);
  /// A gradient sky (unlit; the renderer turns it off in the dark).
  void sky(const std::string& top_rgb, const std::string& horizon_rgb);

  /// A static geom in the worldbody: `attrs` holds type/size/pos/... (without name/user).
  void geom(const std::string& name, const std::string& attrs, const std::string& material,
            double reflectivity);
  /// A light named scene_light_<k> (k counts up from 0).
  void light(const std::string& attrs);

  SceneXml finish(double extent_m, const std::string& description);
  int lightCount() const { return lights_; }

 private:
  std::ostringstream assets_, world_;
  std::vector<TextureImage> textures_;
  int lights_ = 0;
};

/// "x y z" with 4 decimals.
std::string vec3(double x, double y, double z);

}  // namespace rvio::scenes
