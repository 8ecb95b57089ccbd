#include "rvio/sim/harness/sim_run.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "rvio/eval/json_io.h"
#include "rvio/eval/trajectory.h"
#include "rvio/core/random.h"
#include "rvio/sim/render/camera_output.h"
#include "rvio/sim/render/camera_sensor.h"
#include "rvio/sim/world/imu_sensor.h"
#include "rvio/sim/world/mujoco_runtime.h"
#include "rvio/sim/world/radar_sensor.h"
#include "rvio/sensors/radar/radar_io.h"

namespace rvio::sim {

namespace {

using Clock = std::chrono::steady_clock;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File openForWriting(const std::filesystem::path& path, const std::string& header) {
  File f(std::fopen(path.string().c_str(), "w"));
  if (!f) throw std::runtime_error("cannot write " + path.string());
  std::fputs(header.c_str(), f.get());
  return f;
}

void put(std::FILE* f, const Eigen::Vector3d& v) {
  std::fprintf(f, ",%.10g,%.10g,%.10g", v.x(), v.y(), v.z());
}

/// A measured number as manifest.json has always carried it: 10 significant digits.
double tenDigits(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return std::strtod(buf, nullptr);
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

std::string fnv1aHex(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(rvio::hashName(text)));
  return buf;
}

SimRunSummary runSimToFolder(const Scenario& s, const std::string& out_dir, const SimRunInfo& info,
                             const SimOutputs& outputs) {
  const auto t0 = Clock::now();
  SimRunSummary summary;
  const std::filesystem::path dir = std::filesystem::path(out_dir) / s.name;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create run folder " + dir.string() + ": " + ec.message());
  summary.folder = dir.string();

  const std::string config_text = scenarioToYaml(s);
  writeText(dir / "config.yaml", config_text);

  std::unique_ptr<Simulation> sim = makeSimulation(s);
  File gt_csv = openForWriting(dir / "groundtruth.csv",
                               "# t_s,p_x,p_y,p_z,q_x,q_y,q_z,q_w,v_B_x,v_B_y,v_B_z,"
                               "omega_B_x,omega_B_y,omega_B_z,f_B_x,f_B_y,f_B_z\n");
  File imu_csv = openForWriting(dir / "imu.csv", "# t_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n");
  File bias_csv = openForWriting(dir / "imu_bias.csv", "# t_s,b_a_x,b_a_y,b_a_z,b_g_x,b_g_y,b_g_z\n");
  eval::Trajectory tum;

  sim->add(std::make_unique<ImuSensor>(s.sensors.imu, s.seed, [&](const ImuOutput& o) {
    const double t = nsToSeconds(o.measured.t_ns);
    std::fprintf(imu_csv.get(), "%.9f", t);
    put(imu_csv.get(), o.measured.acc_B);
    put(imu_csv.get(), o.measured.gyr_B);
    std::fputc('\n', imu_csv.get());
    std::fprintf(bias_csv.get(), "%.9f", t);
    put(bias_csv.get(), o.accelerometer_bias);
    put(bias_csv.get(), o.gyroscope_bias);
    std::fputc('\n', bias_csv.get());
    ++summary.imu_samples;
  }));
  sim->add(std::make_unique<TruthRecorder>(s.groundtruth_rate_hz, [&](const BodyTruth& b) {
    std::FILE* f = gt_csv.get();
    std::fprintf(f, "%.9f", nsToSeconds(b.t_ns));
    put(f, b.p_IB_I);
    std::fprintf(f, ",%.10g,%.10g,%.10g,%.10g", b.q_IB.x(), b.q_IB.y(), b.q_IB.z(), b.q_IB.w());
    put(f, b.v_B);
    put(f, b.omega_B);
    put(f, b.f_B);
    std::fputc('\n', f);
    tum.push_back(eval::StampedPose{b.t_ns, b.p_IB_I, b.q_IB});
    ++summary.groundtruth_samples;
  }));

  std::ofstream radar_csv;
  if (s.sensors.radar.enabled) {
    const sensors::RadarSettings& radar = s.sensors.radar;
    writeText(dir / "radar.yaml", sensors::radarYaml("radar0", radar.params, radar.extrinsics()));
    radar_csv.open(dir / "radar.csv");
    if (!radar_csv) throw std::runtime_error("cannot write " + (dir / "radar.csv").string());
    sensors::writeRadarCsvHeader(radar_csv);
    sim->add(std::make_unique<RadarSensor>(
        sim->world(), radar.params, s.seed,
        [&](const RadarScan& scan, const sensors::RadarScanStats&) {
          sensors::appendRadarCsv(radar_csv, scan);
          ++summary.radar_scans;
          summary.radar_points += scan.points.size();
        }));
  }

  const TimeNs duration = flightDurationNs(s, sim->trajectory());
  std::unique_ptr<ImageFolderWriter> image_writer;
  std::unique_ptr<ContactSheet> contact_sheet;
  if (s.sensors.camera && (outputs.save_images || outputs.preview)) {
    const sensors::CameraSettings& cam = *s.sensors.camera;
    if (outputs.save_images) {
      image_writer = std::make_unique<ImageFolderWriter>(dir.string());
      writeText(dir / "camchain.yaml", camchainYaml(cam.intrinsics(), s.mounts.cam0));
    }
    if (outputs.preview) {
      contact_sheet = std::make_unique<ContactSheet>(
          static_cast<uint64_t>(nsToSeconds(duration) * cam.rate_hz));
    }
    sim->add(std::make_unique<CameraSensor>(cam, s.seed, [&](const Image& image) {
      if (image_writer) image_writer->write(image);
      if (contact_sheet) contact_sheet->add(image);
      ++summary.camera_frames;
    }));
  }
  const auto t_flight = Clock::now();
  sim->runUntil(duration);
  summary.flight_wall_s = std::chrono::duration<double>(Clock::now() - t_flight).count();
  summary.sim_duration_s = nsToSeconds(sim->now());
  summary.stats = sim->stats();
  for (File* f : {&gt_csv, &imu_csv, &bias_csv}) {
    if (std::ferror(f->get()) || std::fclose(f->release()) != 0) {
      throw std::runtime_error("cannot write the files of run folder " + dir.string());
    }
  }
  if (radar_csv.is_open() && !(radar_csv.flush())) {
    throw std::runtime_error("cannot write " + (dir / "radar.csv").string());
  }
  eval::writeTum((dir / "groundtruth.tum").string(), tum);
  image_writer.reset();  // closes cam0.csv
  if (contact_sheet) contact_sheet->writePng((dir / "preview.png").string());
  summary.real_time_factor =
      summary.flight_wall_s > 0 ? summary.sim_duration_s / summary.flight_wall_s : 0.0;
  summary.total_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();

  nlohmann::ordered_json m;
  m["scenario"] = s.name;
  m["scenario_file"] = s.source_file;
  m["scenario_hash"] = "fnv1a64:" + fnv1aHex(config_text);
  m["seed"] = s.seed;
  m["git_commit"] = info.git_commit;
  m["command_line"] = info.command_line;
  m["mujoco_version"] = mujocoVersion();
  m["scene"] = s.scene.file.empty() ? s.scene.spec.type : s.scene.file;
  m["sim_duration_s"] = tenDigits(summary.sim_duration_s);
  m["physics_rate_hz"] = s.physics_rate_hz;
  m["physics_steps"] = summary.stats.steps;
  m["imu_samples"] = summary.imu_samples;
  m["groundtruth_samples"] = summary.groundtruth_samples;
  m["radar_scans"] = summary.radar_scans;
  m["radar_points"] = summary.radar_points;
  m["camera_frames"] = summary.camera_frames;
  m["tracking_rms_m"] = tenDigits(summary.stats.rmsPositionError());
  m["tracking_max_m"] = tenDigits(summary.stats.max_position_error_m);
  m["saturated_steps"] = summary.stats.saturated_steps;
  m["flight_wall_time_s"] = tenDigits(summary.flight_wall_s);
  m["wall_time_s"] = tenDigits(summary.total_wall_s);
  m["real_time_factor"] = tenDigits(summary.real_time_factor);
  writeText(dir / "manifest.json", eval::dumpJson(m) + "\n");
  return summary;
}

}  // namespace rvio::sim
