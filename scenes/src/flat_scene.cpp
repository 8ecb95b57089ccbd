// "flat": a textured ground plane under a sun. The smallest scene, for tests.
#include <sstream>

#include "generators.h"

namespace rvio::scenes {

SceneXml flatScene(const SceneSpec& spec) {
  checkParams(spec, {"size_m", "reflectivity"});
  const double size = param(spec, "size_m", 100.0);
  const double reflectivity = param(spec, "reflectivity", 0.1);
  if (size <= 0) throw std::invalid_argument("scene 'flat': size_m must be > 0");
  if (reflectivity < 0) throw std::invalid_argument("scene 'flat': reflectivity must be >= 0");
  SceneXml xml;
  xml.assets =
      R"(<texture name="ground_tex" type="2d" builtin="checker" rgb1=".45 .42 .35" rgb2=".30 .28 .22" width="256" height="256" mark="random" random="0.2" markrgb=".8 .8 .7"/>
<material name="ground_mat" texture="ground_tex" texrepeat="40 40"/>)";
  std::ostringstream w;
  w << "<geom name=\"ground\" type=\"plane\" size=\"" << size / 2 << " " << size / 2
    << " 0.1\" material=\"ground_mat\" user=\"" << reflectivity << "\"/>\n"
    << "<light name=\"scene_light_0\" directional=\"true\" pos=\"0 0 50\" dir=\"0.3 0.2 -1\" "
       "diffuse=\"0.8 0.8 0.8\" castshadow=\"false\"/>\n";
  xml.worldbody = w.str();
  xml.extent_m = size / 2;
  xml.description = "flat textured ground";
  return xml;
}

}  // namespace rvio::scenes
