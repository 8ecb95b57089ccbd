#include "scene_xml_builder.h"

#include <iomanip>

namespace rvio::scenes {

std::string vec3(double x, double y, double z) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(4) << x << " " << y << " " << z;
  return s.str();
}

void SceneXmlBuilder::texturedMaterial(const std::string& name, const std::string& type,
                                       const std::string& builtin, const std::string& rgb1,
                                       const std::string& rgb2, const std::string& mark,
                                       double random, int size_px, const std::string& texrepeat,
                                       bool texuniform) {
  assets_ << "<texture name=\"" << name << "_tex\" type=\"" << type << "\" builtin=\"" << builtin
          << "\" rgb1=\"" << rgb1 << "\" rgb2=\"" << rgb2 << "\" mark=\"random\" random=\""
          << random << "\" markrgb=\"" << mark << "\" width=\"" << size_px << "\" height=\""
          << size_px << "\"/>\n"
          << "<material name=\"" << name << "\" texture=\"" << name << "_tex\" texrepeat=\""
          << texrepeat << "\" texuniform=\"" << (texuniform ? "true" : "false")
          << "\" specular=\"0.1\" shininess=\"0.1\"/>\n";
}

void SceneXmlBuilder::proceduralMaterial(const std::string& name, TextureImage image,
                                         const std::string& texrepeat) {
  image.name = name + "_tex";
  assets_ << "<texture name=\"" << image.name << "\" type=\"2d\" builtin=\"flat\" rgb1=\"0.5 0.5 0.5\" "
          << "width=\"" << image.width << "\" height=\"" << image.height << "\"/>\n"
          << "<material name=\"" << name << "\" texture=\"" << image.name << "\" texrepeat=\""
          << texrepeat << "\" texuniform=\"false\" specular=\"0.1\" shininess=\"0.1\"/>\n";
  textures_.push_back(std::move(image));
}

void SceneXmlBuilder::plainMaterial(const std::string& name, const std::string& rgba) {
  assets_ << "<material name=\"" << name << "\" rgba=\"" << rgba << "\" specular=\"0.1\"/>\n";
}

void SceneXmlBuilder::sky(const std::string& top_rgb, const std::string& horizon_rgb) {
  assets_ << "<texture name=\"sky_tex\" type=\"skybox\" builtin=\"gradient\" rgb1=\"" << top_rgb
          << "\" rgb2=\"" << horizon_rgb << "\" width=\"64\" height=\"384\"/>\n";
}

void SceneXmlBuilder::geom(const std::string& name, const std::string& attrs,
                           const std::string& material, double reflectivity) {
  world_ << "<geom name=\"" << name << "\" " << attrs << " material=\"" << material
         << "\" user=\"" << reflectivity << "\"/>\n";
}

void SceneXmlBuilder::light(const std::string& attrs) {
  world_ << "<light name=\"scene_light_" << lights_++ << "\" " << attrs
         << " castshadow=\"false\"/>\n";
}

SceneXml SceneXmlBuilder::finish(double extent_m, const std::string& description) {
  SceneXml xml;
  xml.assets = assets_.str();
  xml.worldbody = world_.str();
  xml.extent_m = extent_m;
  xml.description = description;
  xml.textures = textures_;
  return xml;
}

}  // namespace rvio::scenes
