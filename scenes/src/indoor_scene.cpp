// "indoor" and "fog_rooms": a level of a grid of rectangular rooms behind textured walls, with a
// door at the centre of every inner wall (rooms in a row make a corridor through their doors). Lines through
// cell centres and door centres stay free of furniture, so flight paths can follow them. Ceiling
// lights "scene_light_<k>" (at most 6: GL renders 8 lights and the headlight and the onboard
// light need two) can be switched off; scene_light_0 also carries the ambient light.
#include <algorithm>
#include <cmath>

#include "generators.h"
#include "scene_xml_builder.h"

namespace rvio::scenes {

namespace {

struct LevelDefaults {
  const char* name;
  double cells_x, cells_y, cell_x_m, cell_y_m, height_m, door_m, furniture;
};

SceneXml buildLevel(const SceneSpec& spec, const LevelDefaults& d) {
  checkParams(spec, {"cells_x", "cells_y", "cell_x_m", "cell_y_m", "height_m", "door_m",
                     "furniture", "wall_reflectivity"});
  const std::string what = std::string("scene '") + d.name + "': ";
  const int nx = static_cast<int>(param(spec, "cells_x", d.cells_x));
  const int ny = static_cast<int>(param(spec, "cells_y", d.cells_y));
  const double cx = param(spec, "cell_x_m", d.cell_x_m), cy = param(spec, "cell_y_m", d.cell_y_m);
  const double h = param(spec, "height_m", d.height_m);
  const double door = param(spec, "door_m", d.door_m);
  const int furniture = static_cast<int>(param(spec, "furniture", d.furniture));
  const double wall_refl = param(spec, "wall_reflectivity", 0.8);
  if (nx < 1 || ny < 1) throw std::invalid_argument(what + "cells_x and cells_y must be >= 1");
  if (cx <= 2 || cy <= 2 || h <= 1.5) {
    throw std::invalid_argument(what + "cells must be > 2 m wide and > 1.5 m high");
  }
  if (door <= 0 || door >= std::min(cx, cy) - 0.4) {
    throw std::invalid_argument(what + "door_m must be in (0, cell size - 0.4)");
  }
  if (furniture < 0) throw std::invalid_argument(what + "furniture must be >= 0");

  SceneRandom rng(spec.seed);
  SceneXmlBuilder b;
  // materials: tiles on the floor, speckled plaster in a few tints, posters with strong corners
  b.texturedMaterial("floor", "2d", "checker", ".55 .53 .50", ".30 .29 .28", ".85 .85 .80", 0.08,
                     128, std::to_string(nx * cx / 2.4) + " " + std::to_string(ny * cy / 2.4));
  const char* tints[] = {".75 .72 .65", ".62 .68 .72", ".70 .62 .58", ".66 .70 .60"};
  for (int i = 0; i < 4; ++i) {
    b.texturedMaterial("wall" + std::to_string(i), "cube", "flat", tints[i], tints[i],
                       ".25 .25 .25", 0.12, 256, "1 1", false);
  }
  b.texturedMaterial("ceiling", "cube", "flat", ".6 .6 .6", ".6 .6 .6", ".35 .35 .35", 0.1, 64,
                     "0.5 0.5", true);
  b.texturedMaterial("poster0", "cube", "checker", ".9 .9 .9", ".1 .1 .1", ".5 .1 .1", 0.05, 64,
                     "2 2", true);
  b.texturedMaterial("poster1", "cube", "checker", ".85 .8 .2", ".15 .2 .5", ".9 .9 .9", 0.08, 64,
                     "3 3", true);
  b.texturedMaterial("furniture", "cube", "checker", ".45 .32 .2", ".35 .24 .15", ".8 .7 .5", 0.1,
                     64, "4 4", true);

  const double lx = nx * cx, ly = ny * cy, t = 0.1;  // level size, half wall thickness
  b.geom("floor", "type=\"plane\" size=\"" + vec3(lx / 2, ly / 2, 0.5) + "\" pos=\"" +
                      vec3(lx / 2, ly / 2, 0) + "\"",
         "floor", 0.3);
  b.geom("ceiling", "type=\"box\" size=\"" + vec3(lx / 2, ly / 2, t) + "\" pos=\"" +
                        vec3(lx / 2, ly / 2, h + t) + "\"",
         "ceiling", 0.3);

  // a wall segment from (x0, y0) to (x1, y1), axis-aligned
  int wall_count = 0;
  const auto wall = [&](double x0, double y0, double x1, double y1, const std::string& mat) {
    const double sx = std::max(std::abs(x1 - x0) / 2, t), sy = std::max(std::abs(y1 - y0) / 2, t);
    if (std::abs(x1 - x0) < 1e-6 && std::abs(y1 - y0) < 1e-6) return;
    b.geom("wall" + std::to_string(wall_count++),
           "type=\"box\" size=\"" + vec3(sx, sy, h / 2) + "\" pos=\"" +
               vec3((x0 + x1) / 2, (y0 + y1) / 2, h / 2) + "\"",
           mat, wall_refl);
  };
  // a wall with a centred door, or closed (outer walls)
  const auto wallWithDoor = [&](double x0, double y0, double x1, double y1, bool has_door) {
    const std::string mat = "wall" + std::to_string(rng.index(4));
    if (!has_door) return wall(x0, y0, x1, y1, mat);
    const double mx = (x0 + x1) / 2, my = (y0 + y1) / 2;
    const double ux = (x1 - x0) / std::hypot(x1 - x0, y1 - y0), uy = (y1 - y0) / std::hypot(x1 - x0, y1 - y0);
    wall(x0, y0, mx - ux * door / 2, my - uy * door / 2, mat);
    wall(mx + ux * door / 2, my + uy * door / 2, x1, y1, mat);
    // lintel above the door
    const double lintel = std::min(2.2, h - 0.3);
    b.geom("wall" + std::to_string(wall_count++),
           "type=\"box\" size=\"" + vec3(std::abs(ux) * door / 2 + t, std::abs(uy) * door / 2 + t,
                                         (h - lintel) / 2) +
               "\" pos=\"" + vec3(mx, my, (h + lintel) / 2) + "\"",
           mat, wall_refl);
  };
  for (int i = 0; i <= nx; ++i) {  // walls of constant x
    for (int j = 0; j < ny; ++j) {
      wallWithDoor(i * cx, j * cy, i * cx, (j + 1) * cy, i > 0 && i < nx);
    }
  }
  for (int j = 0; j <= ny; ++j) {  // walls of constant y
    for (int i = 0; i < nx; ++i) {
      wallWithDoor(i * cx, j * cy, (i + 1) * cx, j * cy, j > 0 && j < ny);
    }
  }

  // posters on the walls, clear of the doors (strong corners for the tracker)
  const int posters = 3 * nx * ny;
  for (int k = 0; k < posters; ++k) {
    const int i = rng.index(nx), j = rng.index(ny);
    const int side = rng.index(4);
    const double w = rng.uniform(0.6, 1.4), ph = rng.uniform(0.5, 1.0), z = rng.uniform(1.0, h - 0.8);
    const double along = (rng.uniform(0, 1) < 0.5 ? -1 : 1) * rng.uniform(door / 2 + w / 2 + 0.2,
                                                                           std::max(door / 2 + w / 2 + 0.25, (side < 2 ? cy : cx) / 2 - w / 2 - 0.2));
    double x = (i + 0.5) * cx, y = (j + 0.5) * cy, sx = w / 2, sy = 0.01;
    if (side == 0) { x = i * cx + t + 0.01; y += along; sx = 0.01; sy = w / 2; }
    if (side == 1) { x = (i + 1) * cx - t - 0.01; y += along; sx = 0.01; sy = w / 2; }
    if (side == 2) { y = j * cy + t + 0.01; x += along; }
    if (side == 3) { y = (j + 1) * cy - t - 0.01; x += along; }
    b.geom("poster" + std::to_string(k),
           "type=\"box\" size=\"" + vec3(sx, sy, ph / 2) + "\" pos=\"" + vec3(x, y, z) + "\"",
           "poster" + std::to_string(rng.index(2)), wall_refl);
  }

  // furniture: boxes in the room corners, off the free cross through the cell centre
  for (int k = 0; k < furniture; ++k) {
    const int i = rng.index(nx), j = rng.index(ny);
    const double sx = rng.uniform(0.25, 0.8), sy = rng.uniform(0.25, 0.8), sz = rng.uniform(0.3, 1.2);
    const double free_half = std::max(door / 2, 1.25);
    const double qx = (rng.uniform(0, 1) < 0.5 ? -1 : 1) *
                      rng.uniform(free_half + sx, std::max(free_half + sx + 0.01, cx / 2 - t - sx));
    const double qy = (rng.uniform(0, 1) < 0.5 ? -1 : 1) *
                      rng.uniform(free_half + sy, std::max(free_half + sy + 0.01, cy / 2 - t - sy));
    if (std::abs(qx) + sx > cx / 2 - t || std::abs(qy) + sy > cy / 2 - t) continue;  // no room
    b.geom("furniture" + std::to_string(k),
           "type=\"box\" size=\"" + vec3(sx, sy, sz / 2) + "\" pos=\"" +
               vec3((i + 0.5) * cx + qx, (j + 0.5) * cy + qy, sz / 2) + "\"",
           "furniture", 0.6);
  }

  // ceiling lights spread over the level, at most 6
  const int lights = std::min(6, nx * ny);
  b.light("directional=\"true\" pos=\"" + vec3(lx / 2, ly / 2, h - 0.1) +
          "\" dir=\"0.2 0.1 -1\" diffuse=\"0.3 0.3 0.3\" ambient=\"0.3 0.3 0.3\" "
          "specular=\"0 0 0\"");
  for (int k = 1; k < lights; ++k) {
    const int cell = (k * nx * ny) / lights;
    const int i = cell % nx, j = cell / nx;
    b.light("directional=\"false\" pos=\"" + vec3((i + 0.5) * cx, (j + 0.5) * cy, h - 0.15) +
            "\" dir=\"0 0 -1\" cutoff=\"80\" exponent=\"1\" attenuation=\"1 0 0.01\" "
            "diffuse=\"0.5 0.5 0.45\" specular=\"0.05 0.05 0.05\"");
  }
  return b.finish(std::max(lx, ly) / 2,
                  std::string(d.name) + ": " + std::to_string(nx) + "x" + std::to_string(ny) +
                      " cells of " + std::to_string(cx) + "x" + std::to_string(cy) + " m");
}

}  // namespace

SceneXml indoorScene(const SceneSpec& spec) {
  // 6x3 rooms: long corridors through the doors of each row, side rooms through the others
  return buildLevel(spec, {"indoor", 6, 3, 7.0, 6.0, 3.0, 1.8, 40});
}

SceneXml fogRoomsScene(const SceneSpec& spec) {
  // a few large rooms around which a loop can be flown
  return buildLevel(spec, {"fog_rooms", 3, 2, 9.0, 8.0, 3.5, 2.4, 16});
}

}  // namespace rvio::scenes
