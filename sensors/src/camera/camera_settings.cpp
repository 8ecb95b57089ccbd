#include "rvio/sensors/camera/camera_settings.h"

#include <cmath>
#include <cstdio>

namespace rvio::sensors {

using config::MapReader;

double ExposureSettings::dnPerElectron() const {
  return std::pow(10.0, gain_db / 20.0) * 255.0 / full_well_e;
}

double ExposureSettings::noiseStdDn(double r) const {
  const double electrons = std::min(std::max(r, 0.0) * electronsPerUnit(), full_well_e);
  return dnPerElectron() * std::sqrt(electrons + read_noise_e * read_noise_e);
}

namespace {

std::string msText(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g ms", ms);
  return buf;
}

void readExposure(MapReader r, ExposureSettings& e, double rate_hz) {
  r.optional("exposure_ms", e.exposure_ms, config::positive());
  r.optional("gain_db", e.gain_db, config::range(0.0, 48.0));
  r.optional("full_well_e", e.full_well_e, config::positive());
  r.optional("read_noise_e", e.read_noise_e, config::nonNegative());
  r.optional("black_level_dn", e.black_level_dn, config::range(0.0, 255.0));
  r.optional("noise", e.noise);
  MapReader a = r.map("auto");
  AutoExposureSettings& ae = e.auto_exposure;
  a.optional("enabled", ae.enabled);
  a.optional("target", ae.target, config::openRange(0.0, 1.0));
  a.optional("max_exposure_ms", ae.max_exposure_ms, config::positive());
  a.optional("max_gain_db", ae.max_gain_db, config::range(0.0, 48.0));
  a.optional("max_step_stops", ae.max_step_stops, config::range(0.01, 10.0));
  const double period_ms = 1000.0 / rate_hz;
  if (ae.max_exposure_ms < AutoExposureSettings::kMinExposureMs ||
      ae.max_exposure_ms > period_ms * (1.0 + 1e-12)) {
    a.fail("max_exposure_ms", "must lie in [" + msText(AutoExposureSettings::kMinExposureMs) +
                                  ", " + msText(period_ms) + "] (the frame period, 1000 / rate_hz)");
  }
  a.finish();
  r.finish();
}

void readOnboard(MapReader r, OnboardLightSettings& o) {
  r.optional("enabled", o.enabled);
  r.optional("cutoff_deg", o.cutoff_deg, config::openRange(0.0, 90.0));
  r.optional("exponent", o.exponent, config::range(0.0, 128.0));
  r.optional("intensity", o.intensity, config::nonNegative());
  r.optional("attenuation_quadratic", o.attenuation_quadratic, config::nonNegative());
  r.finish();
}

void readLighting(MapReader r, LightingSettings& l) {
  r.optional("ambient", l.ambient, config::range(0.0, 1.0));
  r.optional("headlight", l.headlight, config::range(0.0, 1.0));
  r.optional("scene_lights", l.scene_lights);
  r.optional("scene_light_scale", l.scene_light_scale, config::nonNegative());
  r.optional("sky", l.sky, config::range(0.0, 1.0));
  readOnboard(r.map("onboard_light"), l.onboard);
  r.finish();
}

void readFog(MapReader r, FogSettings& f) {
  // visibility 0 means "no fog"; a negative one is a mistake, not a request
  r.optional("visibility_m", f.visibility_m, config::nonNegative());
  std::string model = f.model == FogSettings::Model::kGl ? "gl" : "depth";
  if (r.optional("model", model, config::oneOf({"depth", "gl"}))) {
    f.model = model == "gl" ? FogSettings::Model::kGl : FogSettings::Model::kDepth;
  }
  // a number in [0, 1], or `auto`: from the illumination
  const YAML::Node a = r.raw("airlight");
  if (a.IsDefined() && !(a.IsScalar() && a.Scalar() == "auto")) {
    double airlight = 0.0;
    if (r.optional("airlight", airlight, config::range(0.0, 1.0))) f.airlight = airlight;
  }
  r.finish();
}

}  // namespace

CameraSettings CameraSettings::read(MapReader& r) {
  CameraSettings s;
  r.optional("width", s.width, config::intRange(1, 4096));
  r.optional("height", s.height, config::intRange(1, 4096));
  r.optional("fov_deg", s.fov_deg, config::openRange(0.0, 180.0));
  r.optional("rate_hz", s.rate_hz, config::range(0.1, 1000.0));
  r.optional("blur_subframes", s.blur_subframes, config::intRange(1, 32));
  r.optional("shadows", s.shadows);
  r.optional("near_m", s.near_m, config::positive());
  r.optional("far_m", s.far_m, config::positive());
  if (s.far_m <= s.near_m) r.fail("far_m", "must be greater than near_m");
  r.optional("p_BC_B", s.p_BC_B);
  r.optional("pitch_down_deg", s.pitch_down_deg, config::range(-90.0, 90.0));
  readExposure(r.map("exposure"), s.exposure, s.rate_hz);
  if (s.exposure.exposure_ms * 1e-3 * s.rate_hz > 1.0) {
    r.fail("exposure", "exposure_ms must fit in the frame period (1000 / rate_hz ms)");
  }
  readLighting(r.map("lighting"), s.lighting);
  readFog(r.map("fog"), s.fog);
  r.finish();
  return s;
}

namespace {
template <class T>
void put(YAML::Emitter& out, const char* key, const T& value) {
  out << YAML::Key << key << YAML::Value << value;
}
}  // namespace

void CameraSettings::write(YAML::Emitter& out) const {
  put(out, "width", width);
  put(out, "height", height);
  put(out, "fov_deg", fov_deg);
  put(out, "rate_hz", rate_hz);
  put(out, "blur_subframes", blur_subframes);
  put(out, "shadows", shadows);
  put(out, "near_m", near_m);
  put(out, "far_m", far_m);
  out << YAML::Key << "p_BC_B" << YAML::Value << YAML::Flow << YAML::BeginSeq << p_BC_B.x()
      << p_BC_B.y() << p_BC_B.z() << YAML::EndSeq;
  put(out, "pitch_down_deg", pitch_down_deg);
  out << YAML::Key << "exposure" << YAML::Value << YAML::BeginMap;
  put(out, "exposure_ms", exposure.exposure_ms);
  put(out, "gain_db", exposure.gain_db);
  put(out, "full_well_e", exposure.full_well_e);
  put(out, "read_noise_e", exposure.read_noise_e);
  put(out, "black_level_dn", exposure.black_level_dn);
  put(out, "noise", exposure.noise);
  const AutoExposureSettings& ae = exposure.auto_exposure;
  out << YAML::Key << "auto" << YAML::Value << YAML::BeginMap;
  put(out, "enabled", ae.enabled);
  put(out, "target", ae.target);
  put(out, "max_exposure_ms", ae.max_exposure_ms);
  put(out, "max_gain_db", ae.max_gain_db);
  put(out, "max_step_stops", ae.max_step_stops);
  out << YAML::EndMap;
  out << YAML::EndMap << YAML::Key << "lighting" << YAML::Value << YAML::BeginMap;
  put(out, "ambient", lighting.ambient);
  put(out, "headlight", lighting.headlight);
  put(out, "scene_lights", lighting.scene_lights);
  put(out, "scene_light_scale", lighting.scene_light_scale);
  put(out, "sky", lighting.sky);
  out << YAML::Key << "onboard_light" << YAML::Value << YAML::BeginMap;
  put(out, "enabled", lighting.onboard.enabled);
  put(out, "cutoff_deg", lighting.onboard.cutoff_deg);
  put(out, "exponent", lighting.onboard.exponent);
  put(out, "intensity", lighting.onboard.intensity);
  put(out, "attenuation_quadratic", lighting.onboard.attenuation_quadratic);
  out << YAML::EndMap << YAML::EndMap << YAML::Key << "fog" << YAML::Value << YAML::BeginMap;
  put(out, "visibility_m", fog.visibility_m);
  put(out, "model", std::string(fog.model == FogSettings::Model::kGl ? "gl" : "depth"));
  if (fog.airlight) {
    put(out, "airlight", *fog.airlight);
  } else {
    put(out, "airlight", std::string("auto"));
  }
  out << YAML::EndMap;
}

PinholeIntrinsics CameraSettings::intrinsics() const {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * fov_deg * M_PI / 180.0);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

double CameraSettings::fovyDeg() const {
  const PinholeIntrinsics k = intrinsics();
  return 2.0 * std::atan(0.5 * height / k.fy) * 180.0 / M_PI;
}

SensorExtrinsics CameraSettings::extrinsics() const {
  Eigen::Matrix3d R_BC0;
  R_BC0.col(0) = -Eigen::Vector3d::UnitY();
  R_BC0.col(1) = -Eigen::Vector3d::UnitZ();
  R_BC0.col(2) = Eigen::Vector3d::UnitX();
  // a positive rotation about y_B turns x_B towards -z_B: the axis looks down
  const Eigen::AngleAxisd pitch(pitch_down_deg * M_PI / 180.0, Eigen::Vector3d::UnitY());
  SensorExtrinsics e;
  e.q_BS = Eigen::Quaterniond(pitch.toRotationMatrix() * R_BC0).normalized();
  e.p_BS_B = p_BC_B;
  return e;
}

TimeNs CameraSettings::periodNs() const { return secondsToNs(1.0 / rate_hz); }

}  // namespace rvio::sensors
