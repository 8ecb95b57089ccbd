#include "rvio/sim/harness/live_run.h"

#include <chrono>
#include <stdexcept>

#include "rvio/sim/render/camera_sensor.h"
#include "rvio/sim/world/imu_sensor.h"
#include "rvio/sim/world/radar_sensor.h"
#include "rvio/sim/pipeline/run_pipeline.h"

namespace rvio::sim {

DatasetCalibration scenarioCalibration(const Scenario& s) {
  DatasetCalibration c;
  const sensors::ImuParams& imu = s.sensors.imu;
  c.imu.rate_hz = imu.rate_hz;
  c.imu.accelerometer_noise_density = imu.accelerometer_noise_density;
  c.imu.accelerometer_random_walk = imu.accelerometer_random_walk;
  c.imu.gyroscope_noise_density = imu.gyroscope_noise_density;
  c.imu.gyroscope_random_walk = imu.gyroscope_random_walk;
  if (s.sensors.camera) c.camera = s.sensors.camera->intrinsics();
  if (s.sensors.radar.enabled) c.radar = s.sensors.radar.params;
  c.T_BR = s.mounts.radar0;
  c.T_BC = s.mounts.cam0;
  return c;
}

FlightRecord flyScenario(const Scenario& s, MessageSink& stream,
                         const std::function<void(const FlightProgress&)>& progress) {
  using Clock = std::chrono::steady_clock;
  FlightRecord record;
  record.calibration = scenarioCalibration(s);
  std::unique_ptr<Simulation> sim = makeSimulation(s);

  Eigen::Vector3d b_a = Eigen::Vector3d::Zero(), b_g = Eigen::Vector3d::Zero();
  sim->add(std::make_unique<ImuSensor>(s.sensors.imu, s.seed, [&](const ImuOutput& o) {
    b_a = o.accelerometer_bias;
    b_g = o.gyroscope_bias;
    ++record.imu_samples;
    stream.onImu(o.measured);
  }));
  if (s.sensors.camera && s.sensors.camera->blur_subframes > 1) {
    // a blurred frame is exposed after its mid-exposure stamp, so it would arrive out of the
    // stream's order (and a replay could not reproduce when it arrived)
    throw std::invalid_argument(s.source_file + ": sensors.camera.blur_subframes > 1 (motion blur) "
                                "is not supported by radvio run / record yet");
  }
  if (s.sensors.camera) {
    sim->add(std::make_unique<CameraSensor>(*s.sensors.camera, s.seed, [&](const Image& image) {
      ++record.images;
      stream.onImage(image);
    }));
  }
  if (record.calibration.radar) {
    sim->add(std::make_unique<RadarSensor>(
        sim->world(), *record.calibration.radar, s.seed,
        [&](const RadarScan& scan, const sensors::RadarScanStats&) {
          ++record.radar_scans;
          stream.onRadar(scan);
        }));
  }
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  sim->add(std::make_unique<TruthRecorder>(s.groundtruth_rate_hz, [&](const BodyTruth& b) {
    GroundTruthState g;
    g.t_ns = b.t_ns;
    g.p_IB_I = b.p_IB_I;
    g.q_IB = b.q_IB;
    g.v_I = b.v_I;
    g.b_a = b_a;
    g.b_g = b_g;
    if (!record.ground_truth.empty()) record.length_m += (b.p_IB_I - previous).norm();
    previous = b.p_IB_I;
    record.ground_truth.push_back(g);
  }));

  const TimeNs end = flightDurationNs(s, sim->trajectory());
  const auto t0 = Clock::now();
  for (TimeNs t = 0; t < end;) {
    t = std::min(end, t + kNsPerSecond);
    sim->runUntil(t);
    record.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (progress) progress({nsToSeconds(t), nsToSeconds(end), record.wall_s});
  }
  record.duration_s = nsToSeconds(sim->now());
  record.stats = sim->stats();
  return record;
}

DatasetInfo datasetInfo(const Scenario& s, const FlightRecord& flight) {
  DatasetInfo info;
  info.name = s.name;
  info.seed = s.seed;
  info.drift_variant = s.expected.drift_variant;
  info.length_m = flight.length_m;
  info.duration_s = flight.duration_s;
  info.estimator.radar_rotation_prior_error_deg = s.estimator.radar_rotation_prior_error_deg;
  info.faults = s.faults;
  return info;
}

eval::RunOutput runOutput(const std::string& name, const DatasetInfo& info,
                          const DatasetCalibration& calibration,
                          const std::vector<GroundTruthState>& ground_truth,
                          std::optional<double> real_time_factor) {
  eval::RunOutput run;
  run.scenario = name;
  run.ground_truth = groundTruthTrajectory(ground_truth);
  run.length_m = info.length_m;
  run.duration_s = info.duration_s;
  run.real_time_factor = real_time_factor;
  run.drift_variant = info.drift_variant;
  if (calibration.radar) {
    eval::ExtrinsicRecord truth;
    truth.p_BR_B = calibration.T_BR.p_BS_B;
    truth.q_BR = calibration.T_BR.q_BS;
    run.radar_extrinsic_truth = truth;
  }
  return run;
}

}  // namespace rvio::sim
