// "field": an open field of grass-like ground with LOW radar reflectivity and very few objects
// (a few hay bales and posts, a distant tree line for the camera), as in the paper's field runs.
#include <cmath>

#include "generators.h"
#include "rvio/scenes/grass_texture.h"
#include "scene_xml_builder.h"

namespace rvio::scenes {

SceneXml fieldScene(const SceneSpec& spec) {
  checkParams(spec, {"size_m", "objects", "ground_reflectivity", "treeline"});
  const double size = param(spec, "size_m", 600.0);
  const int objects = static_cast<int>(param(spec, "objects", 12));
  const double ground_refl = param(spec, "ground_reflectivity", 0.02);
  const bool treeline = param(spec, "treeline", 1.0) != 0.0;
  if (size <= 0) throw std::invalid_argument("scene 'field': size_m must be > 0");
  if (objects < 0) throw std::invalid_argument("scene 'field': objects must be >= 0");
  if (ground_refl < 0) throw std::invalid_argument("scene 'field': ground_reflectivity must be >= 0");

  SceneRandom rng(spec.seed);
  SceneXmlBuilder b;
  b.sky(".40 .58 .85", ".85 .9 .95");
  // grass with tufts, stripes and soil at every scale (grass_texture.h): 1024 texels of 2 cm,
  // a 20.48 m tile
  const double repeat = size / 20.48;
  b.proceduralMaterial("grass", grassTexture(spec.seed, 1024),
                       std::to_string(repeat) + " " + std::to_string(repeat));
  b.texturedMaterial("hay", "cube", "flat", ".78 .68 .40", ".78 .68 .40", ".45 .38 .20", 0.3, 32,
                     "1 1");
  b.texturedMaterial("post", "cube", "flat", ".45 .35 .25", ".45 .35 .25", ".2 .15 .1", 0.3, 32,
                     "1 1");
  b.texturedMaterial("treeline", "cube", "flat", ".16 .30 .12", ".16 .30 .12", ".40 .55 .25", 0.3,
                     64, "1 1");
  const double half = size / 2;
  b.geom("ground", "type=\"plane\" size=\"" + vec3(half, half, 2.0) + "\"", "grass", ground_refl);
  b.light("directional=\"true\" pos=\"0 0 100\" dir=\"0.3 0.4 -1\" diffuse=\"0.8 0.8 0.75\" "
          "ambient=\"0.25 0.25 0.25\" specular=\"0.1 0.1 0.1\"");
  for (int i = 0; i < objects; ++i) {
    const double x = rng.uniform(-0.9 * half, 0.9 * half), y = rng.uniform(-0.9 * half, 0.9 * half);
    const std::string name = "object" + std::to_string(i);
    if (rng.index(2) == 0) {  // hay bale, lying
      b.geom(name, "type=\"cylinder\" size=\"0.6 0.6\" pos=\"" + vec3(x, y, 0.6) +
                       "\" euler=\"90 0 " + std::to_string(rng.uniform(0, 180)) + "\"",
             "hay", 0.3);
    } else {  // wooden post
      b.geom(name, "type=\"cylinder\" size=\"0.08 0.75\" pos=\"" + vec3(x, y, 0.75) + "\"", "post",
             0.4);
    }
  }
  if (treeline) {  // far edges: long low boxes, textured, visible on the horizon
    const double e = half - 2.0;
    b.geom("treeline_n", "type=\"box\" size=\"" + vec3(half, 2, 6) + "\" pos=\"" + vec3(0, e, 6) + "\"",
           "treeline", 0.3);
    b.geom("treeline_s", "type=\"box\" size=\"" + vec3(half, 2, 6) + "\" pos=\"" + vec3(0, -e, 6) + "\"",
           "treeline", 0.3);
    b.geom("treeline_e", "type=\"box\" size=\"" + vec3(2, half, 6) + "\" pos=\"" + vec3(e, 0, 6) + "\"",
           "treeline", 0.3);
    b.geom("treeline_w", "type=\"box\" size=\"" + vec3(2, half, 6) + "\" pos=\"" + vec3(-e, 0, 6) + "\"",
           "treeline", 0.3);
  }
  return b.finish(half, "field: " + std::to_string(static_cast<int>(size)) + " m of grass, " +
                            std::to_string(objects) + " objects");
}

}  // namespace rvio::scenes
