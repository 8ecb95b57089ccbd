// Scenes: the static world the quadrotor flies through, as MJCF fragments generated from a seed.
//
// Contract with sim/ (which wraps the fragments into one MJCF model with the quadrotor):
//  * `assets` holds <texture>/<material> elements; `worldbody` holds static <geom>s (directly in
//    the worldbody, never in their own bodies: that is 10x slower in MuJoCo) and <light>s.
//  * Every geom carries its radar reflectivity as user data, `user="<reflectivity>"` (a linear
//    factor, 1.0 = a reference reflector). The model declares <size nuser_geom="1"/>.
//  * Geom group 0..2 are world; group 3 is reserved for the quadrotor (hidden from the camera and
//    excluded from radar rays).
//  * Scene lights are named "scene_light_<k>" so scenarios can dim or switch them off.
//  * `textures` holds procedural texel data (MuJoCo's builtins have one scale only): `assets`
//    declares each as a 2-D texture of its name and size, and sim/ writes the texels over it
//    after compiling the model, before any renderer uploads the textures.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rvio::scenes {

/// Texels of a procedural 2-D texture, row-major RGB, 3 bytes per texel (MuJoCo's tex_rgb).
struct TextureImage {
  std::string name;  ///< the <texture> element's name
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

struct SceneXml {
  std::string assets;     ///< children of <asset>
  std::string worldbody;  ///< children of <worldbody>
  double extent_m = 50.0;  ///< characteristic size (MuJoCo scales znear/zfar by it)
  std::string description;  ///< one line, for logs and manifests
  std::vector<TextureImage> textures;  ///< procedural texels of textures declared in `assets`
};

/// What a scenario asks for: a generator name, a seed and numeric parameters.
struct SceneSpec {
  std::string type;  ///< e.g. "flat", "forest"
  uint64_t seed = 0;
  std::map<std::string, double> params;
};

/// A generator: builds the fragments; throws std::invalid_argument naming an unknown parameter
/// or a value out of range.
using SceneGenerator = SceneXml (*)(const SceneSpec&);

/// Names of the registered generators.
std::vector<std::string> sceneTypes();
/// Builds a scene; throws std::invalid_argument for an unknown type (listing the known ones).
SceneXml generateScene(const SceneSpec& spec);

/// Registers an extra generator at run time (the built-in ones are listed in src/generators.h).
bool registerScene(const std::string& type, SceneGenerator generator);

/// Parameter access for generators: `param(spec, "trees", 300)` returns the value or the default;
/// `checkParams(spec, {"trees", ...})` throws on unknown parameter names.
double param(const SceneSpec& spec, const std::string& name, double default_value);
void checkParams(const SceneSpec& spec, const std::vector<std::string>& allowed);

}  // namespace rvio::scenes
