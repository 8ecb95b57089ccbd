#include "rvio/ros/bag_layout.h"

#include <filesystem>
#include <stdexcept>

#include "rvio/config/yaml_config.h"

namespace rvio::ros1 {
namespace {

// What a preset changes of the radvio layout; an empty topic is not read.
struct Preset {
  const char* name;
  const char* imu;
  const char* image;
  const char* camera_info;
  const char* radar;
  const char* doppler;
  const char* snr;
};

// radvio's own bag carries ground truth and calibration; the others need the calibration files.
constexpr Preset kForeign[] = {
    {"radvio-released", "/vectornav_driver_node/imu/data", "/cam0/image_raw", "", "/radar/cloud",
     "doppler", "snr"},
    {"irs", "/sensor_platform/imu", "/sensor_platform/camera_visual/img", "",
     "/sensor_platform/radar/scan", "v_doppler_mps", "snr_db"},
    {"brio", "/vectornav_driver_node/imu/data", "/cam0/image_raw", "", "/radar/cloud", "doppler",
     "snr"},
    {"ti-mmwave", "/vectornav_driver_node/imu/data", "/cam0/image_raw", "",
     "/mmWaveDataHdl/RScanVelocity", "velocity", "intensity"},
};

std::string relativeTo(const std::string& file, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(file).parent_path() / path).lexically_normal().string();
}

// Reads the string keys of the map `key` into `names`; finishes the map unless told not to.
config::MapReader readNames(config::MapReader& parent, const std::string& key,
                            std::initializer_list<std::pair<const char*, std::string*>> names,
                            bool finish = true) {
  config::MapReader m = parent.map(key);
  for (const auto& [name, out] : names) m.optional(name, *out);
  if (finish) m.finish();
  return m;
}

}  // namespace

std::vector<std::string> bagLayoutPresets() {
  std::vector<std::string> names = {"radvio"};
  for (const Preset& p : kForeign) names.push_back(p.name);
  return names;
}

BagLayout bagLayoutPreset(const std::string& name) {
  if (name == "radvio") return BagLayout{};
  for (const Preset& p : kForeign) {
    if (name != p.name) continue;
    BagLayout l;
    l.preset = p.name;
    l.topics = {p.imu, p.image, p.camera_info, p.radar, "", "", "/tf_static", ""};
    l.radar_fields.doppler = p.doppler;
    l.radar_fields.snr = p.snr;
    return l;
  }
  std::string allowed;
  for (const std::string& p : bagLayoutPresets()) allowed += (allowed.empty() ? "" : ", ") + p;
  throw std::invalid_argument("unknown bag layout preset '" + name + "' (allowed: " + allowed + ")");
}

BagLayout readBagLayout(const std::string& path) {
  config::Diagnostics diag(path);
  const YAML::Node root = config::loadYamlFile(path, diag);
  diag.throwIfAny();
  config::MapReader r(root, "", diag);
  std::string preset = "radvio";
  const std::vector<std::string> presets = bagLayoutPresets();
  r.optional("preset", preset, config::oneOf(presets));
  diag.throwIfAny();
  BagLayout l = bagLayoutPreset(preset);
  r.optional("name", l.name);
  BagTopics& t = l.topics;
  readNames(r, "topics", {{"imu", &t.imu}, {"image", &t.image}, {"camera_info", &t.camera_info},
                          {"radar", &t.radar}, {"pose", &t.pose}, {"odometry", &t.odometry},
                          {"tf_static", &t.tf_static},
                          {"calibration_prefix", &t.calibration_prefix}});
  RadarFields& f = l.radar_fields;
  config::MapReader fields = readNames(
      r, "radar_fields",
      {{"x", &f.x}, {"y", &f.y}, {"z", &f.z}, {"doppler", &f.doppler}, {"snr", &f.snr}}, false);
  fields.optional("doppler_sign", f.doppler_sign, config::Check<double>([](const double& s) {
                    return s == 1.0 || s == -1.0 ? std::string() : std::string("1 or -1");
                  }));
  fields.finish();
  BagFrames& fr = l.frames;
  readNames(r, "frames", {{"world", &fr.world}, {"body", &fr.body}, {"camera", &fr.camera},
                          {"radar", &fr.radar}});
  BagCalibrationFiles& c = l.calibration;
  readNames(r, "calibration", {{"camchain", &c.camchain}, {"imu", &c.imu}, {"radar", &c.radar},
                               {"dataset", &c.dataset_info}});
  r.finish();
  diag.throwIfAny();
  for (std::string* p : {&l.calibration.camchain, &l.calibration.imu, &l.calibration.radar,
                         &l.calibration.dataset_info}) {
    *p = relativeTo(path, *p);
  }
  return l;
}

}  // namespace rvio::ros1
