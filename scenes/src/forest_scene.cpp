// "forest": trunks of varied radius and height (low-poly cylinders), undergrowth (bushes) and
// clutter (rocks, fallen logs) on a textured forest floor. Optionally an elliptic lane
// x²/a² + y²/b² = 1 of a given width is kept free of obstacles for a flight path.
#include <cmath>

#include "generators.h"
#include "scene_xml_builder.h"

namespace rvio::scenes {

namespace {

// distance-like measure from the lane centre line (exact on the axes of the ellipse)
double laneDistance(double x, double y, double a, double b) {
  const double rho = std::sqrt(x * x / (a * a) + y * y / (b * b));
  return std::abs(rho - 1.0) * std::min(a, b);
}

}  // namespace

SceneXml forestScene(const SceneSpec& spec) {
  checkParams(spec, {"size_m", "trees", "clutter", "lane_a_m", "lane_b_m", "lane_width_m",
                     "ground_reflectivity", "trunk_reflectivity"});
  const double size = param(spec, "size_m", 100.0);
  const int trees = static_cast<int>(param(spec, "trees", 300));
  const int clutter = static_cast<int>(param(spec, "clutter", 250));
  const double lane_a = param(spec, "lane_a_m", 0.0), lane_b = param(spec, "lane_b_m", 0.0);
  const double lane_w = param(spec, "lane_width_m", 4.0);
  const double ground_refl = param(spec, "ground_reflectivity", 0.15);
  const double trunk_refl = param(spec, "trunk_reflectivity", 0.6);
  if (size <= 0) throw std::invalid_argument("scene 'forest': size_m must be > 0");
  if (trees < 0 || clutter < 0) throw std::invalid_argument("scene 'forest': counts must be >= 0");
  if ((lane_a > 0) != (lane_b > 0) || lane_a < 0 || lane_b < 0 || lane_w < 0) {
    throw std::invalid_argument("scene 'forest': lane_a_m and lane_b_m must both be > 0 or both 0");
  }

  SceneRandom rng(spec.seed);
  SceneXmlBuilder b;
  b.sky(".45 .6 .8", ".85 .88 .9");
  // forest floor: dark soil with light leaf litter, texels of ~3 cm
  b.texturedMaterial("floor", "2d", "checker", ".30 .26 .18", ".24 .21 .15", ".75 .70 .55", 0.25,
                     256, std::to_string(size / 7.5) + " " + std::to_string(size / 7.5));
  b.texturedMaterial("bark", "cube", "flat", ".35 .27 .20", ".35 .27 .20", ".12 .09 .07", 0.3, 64,
                     "1 1", false);
  b.texturedMaterial("bark_light", "cube", "flat", ".55 .50 .45", ".55 .50 .45", ".20 .18 .16",
                     0.3, 64, "1 1", false);
  b.texturedMaterial("leaves", "cube", "flat", ".20 .38 .15", ".20 .38 .15", ".55 .75 .35", 0.35,
                     32, "1 1", false);
  b.texturedMaterial("rock", "cube", "flat", ".50 .50 .48", ".50 .50 .48", ".25 .25 .25", 0.3, 32,
                     "1 1", false);

  const double half = size / 2;
  b.geom("ground", "type=\"plane\" size=\"" + vec3(half, half, 1.0) + "\"", "floor", ground_refl);
  b.light("directional=\"true\" pos=\"0 0 60\" dir=\"0.35 0.25 -1\" diffuse=\"0.75 0.75 0.72\" "
          "ambient=\"0.25 0.25 0.25\" specular=\"0.1 0.1 0.1\"");

  const auto in_lane = [&](double x, double y, double margin) {
    return lane_a > 0 && laneDistance(x, y, lane_a, lane_b) < 0.5 * lane_w + margin;
  };
  for (int i = 0; i < trees; ++i) {
    double x = 0, y = 0, r = 0;
    for (int attempt = 0; attempt < 50; ++attempt) {
      x = rng.uniform(-half, half);
      y = rng.uniform(-half, half);
      r = rng.uniform(0.1, 0.35);
      if (!in_lane(x, y, r)) break;
    }
    if (in_lane(x, y, r)) continue;
    const double h = rng.uniform(3.0, 9.0);
    b.geom("tree" + std::to_string(i),
           "type=\"cylinder\" size=\"" + std::to_string(r) + " " + std::to_string(h / 2) +
               "\" pos=\"" + vec3(x, y, h / 2) + "\"",
           rng.uniform(0, 1) < 0.7 ? "bark" : "bark_light", trunk_refl);
  }
  for (int i = 0; i < clutter; ++i) {
    const double x = rng.uniform(-half, half), y = rng.uniform(-half, half);
    const int kind = rng.index(3);
    const double s = rng.uniform(0.15, 0.6);
    if (in_lane(x, y, s)) continue;
    const std::string name = "clutter" + std::to_string(i);
    const double yaw = rng.uniform(0, 180);
    if (kind == 0) {  // bush
      b.geom(name, "type=\"ellipsoid\" size=\"" + vec3(s, s * rng.uniform(0.6, 1.2), s * 0.7) +
                       "\" pos=\"" + vec3(x, y, s * 0.5) + "\" euler=\"0 0 " +
                       std::to_string(yaw) + "\"",
             "leaves", 0.2);
    } else if (kind == 1) {  // rock
      b.geom(name, "type=\"box\" size=\"" + vec3(s * 0.8, s * 0.6, s * 0.4) + "\" pos=\"" +
                       vec3(x, y, s * 0.3) + "\" euler=\"" + vec3(rng.uniform(-15, 15),
                                                               rng.uniform(-15, 15), yaw) + "\"",
             "rock", 0.5);
    } else {  // fallen log
      b.geom(name, "type=\"cylinder\" size=\"" + std::to_string(s * 0.3) + " " +
                       std::to_string(s * 2.5) + "\" pos=\"" + vec3(x, y, s * 0.3) +
                       "\" euler=\"90 0 " + std::to_string(yaw) + "\"",
             "bark", 0.4);
    }
  }
  return b.finish(half, "forest: " + std::to_string(trees) + " trunks, " + std::to_string(clutter) +
                            " clutter on " + std::to_string(static_cast<int>(size)) + " m square");
}

}  // namespace rvio::scenes
