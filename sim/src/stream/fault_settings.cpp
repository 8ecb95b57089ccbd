// The `faults` section of a scenario (rvio/sim/faults.h).
#include <cmath>

#include "rvio/sim/stream/faults.h"

namespace rvio::sim {

namespace {

constexpr const char* kStreamKeys[3] = {"imu", "camera", "radar"};
constexpr double kMaxOffsetS = 0.25;

void readInterval(config::MapReader& parent, const std::string& key,
                  std::optional<FaultInterval>& out, std::string* mode) {
  config::MapReader r = parent.map(key);
  if (!r.present()) return;
  FaultInterval interval;
  const bool ok = r.required("start_s", interval.start_s, config::range(0.0, 86400.0)) &&
                  r.required("end_s", interval.end_s, config::range(0.0, 86400.0));
  if (ok && !(interval.end_s > interval.start_s)) {
    r.fail("end_s", "must be after start_s (" + std::to_string(interval.start_s) + " s)");
  }
  if (mode) r.optional("mode", *mode, config::oneOf({"black", "drop"}));
  r.finish();
  if (ok) out = interval;
}

void readPerStream(config::MapReader& parent, const std::string& key, std::array<double, 3>& out,
                   const config::Check<double>& check, bool with_imu) {
  config::MapReader r = parent.map(key);
  for (int s = with_imu ? 0 : 1; s < 3; ++s) r.optional(kStreamKeys[s], out[s], check);
  r.finish();
}

}  // namespace

void readFaultSettings(config::MapReader& r, FaultSettings& f) {
  uint64_t seed = 0;
  if (r.optional("seed", seed)) f.seed = seed;
  readInterval(r, "camera_blackout", f.camera_blackout, &f.camera_blackout_mode);
  readInterval(r, "radar_outage", f.radar_outage, nullptr);
  readPerStream(r, "drop", f.drop_probability, config::range(0.0, 1.0), true);
  readPerStream(r, "duplicate", f.duplicate_probability, config::range(0.0, 1.0), true);
  // the IMU is the time reference: offsets are of the camera and the radar against it
  readPerStream(r, "time_offset_s", f.time_offset_s, config::range(-kMaxOffsetS, kMaxOffsetS),
                false);
  r.finish();
}

void writeFaultSettings(YAML::Emitter& out, const FaultSettings& f) {
  if (f.seed) out << YAML::Key << "seed" << YAML::Value << *f.seed;
  const auto interval = [&out](const char* key, const FaultInterval& i, const std::string* mode) {
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "start_s" << YAML::Value << i.start_s;
    out << YAML::Key << "end_s" << YAML::Value << i.end_s;
    if (mode) out << YAML::Key << "mode" << YAML::Value << *mode;
    out << YAML::EndMap;
  };
  if (f.camera_blackout) interval("camera_blackout", *f.camera_blackout, &f.camera_blackout_mode);
  if (f.radar_outage) interval("radar_outage", *f.radar_outage, nullptr);
  const auto perStream = [&out](const char* key, const std::array<double, 3>& v, int first) {
    bool any = false;
    for (int s = first; s < 3; ++s) any = any || v[s] != 0.0;
    if (!any) return;
    out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (int s = first; s < 3; ++s) out << YAML::Key << kStreamKeys[s] << YAML::Value << v[s];
    out << YAML::EndMap;
  };
  perStream("drop", f.drop_probability, 0);
  perStream("duplicate", f.duplicate_probability, 0);
  perStream("time_offset_s", f.time_offset_s, 1);
}

bool FaultInterval::contains(TimeNs t_ns) const {
  return t_ns >= secondsToNs(start_s) && t_ns < secondsToNs(end_s);
}

bool FaultSettings::any() const {
  bool any = camera_blackout || radar_outage;
  for (int s = 0; s < 3; ++s) {
    any = any || drop_probability[s] > 0 || duplicate_probability[s] > 0 || time_offset_s[s] != 0;
  }
  return any;
}

}  // namespace rvio::sim
