#include "rvio/eval/run_folder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "rvio/eval/drift.h"

namespace rvio::eval {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open(const std::string& path) {
  File f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot be written");
  return f;
}

void close(File f, const std::string& path) {
  if (std::fclose(f.release()) != 0) throw std::runtime_error(path + ": write failed");
}

}  // namespace

void writeRadarUpdatesCsv(const std::string& path, const std::vector<RadarUpdateRecord>& rows) {
  File f = open(path);
  std::fprintf(f.get(), "t,radar_points,doppler_inliers,speed\n");
  for (const RadarUpdateRecord& r : rows) {
    std::fprintf(f.get(), "%.9f,%d,%d,", nsToSeconds(r.t_ns), r.radar_points, r.doppler_inliers);
    if (std::isfinite(r.speed_mps)) std::fprintf(f.get(), "%.6f", r.speed_mps);
    std::fprintf(f.get(), "\n");
  }
  close(std::move(f), path);
}

void writeExtrinsicsCsv(const std::string& path, const std::vector<ExtrinsicRecord>& rows) {
  File f = open(path);
  std::fprintf(f.get(), "t,px,py,pz,qx,qy,qz,qw\n");
  for (const ExtrinsicRecord& r : rows) {
    const Eigen::Quaterniond q = r.q_BR.normalized();
    std::fprintf(f.get(),
                 "%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n",
                 nsToSeconds(r.t_ns),
                 r.p_BR_B.x(),
                 r.p_BR_B.y(),
                 r.p_BR_B.z(),
                 q.x(),
                 q.y(),
                 q.z(),
                 q.w());
  }
  close(std::move(f), path);
}

std::vector<ExtrinsicError> extrinsicErrors(const std::vector<ExtrinsicRecord>& estimate,
                                            const ExtrinsicRecord& truth) {
  std::vector<ExtrinsicError> out;
  out.reserve(estimate.size());
  const Eigen::Quaterniond q_true_inv = truth.q_BR.normalized().conjugate();
  for (const ExtrinsicRecord& r : estimate) {
    const Eigen::Quaterniond d = q_true_inv * r.q_BR.normalized();
    // angle of the shorter way round: 2 atan2(|vec|, |w|)
    const double angle = 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
    out.push_back({r.t_ns, angle * 180.0 / M_PI, (r.p_BR_B - truth.p_BR_B).norm()});
  }
  return out;
}

void writeExtrinsicErrorCsv(const std::string& path, const std::vector<ExtrinsicError>& rows) {
  File f = open(path);
  std::fprintf(f.get(), "t,rotation_error_deg,translation_error_m\n");
  for (const ExtrinsicError& e : rows) {
    std::fprintf(f.get(), "%.9f,%.6f,%.6f\n", nsToSeconds(e.t_ns), e.rotation_deg, e.translation_m);
  }
  close(std::move(f), path);
}

RunMetrics writeRunFolder(const std::string& dir, const RunOutput& run, EvaluationOptions options) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };

  writeTum(path("groundtruth.tum"), run.ground_truth);
  if (run.radar_extrinsic_truth) {
    writeExtrinsicsCsv(path("extrinsics_truth.csv"), {*run.radar_extrinsic_truth});
  }
  RunMetrics metrics;
  metrics.scenario = run.scenario;
  metrics.length_m = run.length_m ? run.length_m : pathLength(run.ground_truth);
  metrics.duration_s = run.duration_s;
  metrics.real_time_factor = run.real_time_factor;
  metrics.drift_variant = run.drift_variant;
  options.path_length_m = metrics.length_m;
  fs::create_directories(path(kGroundTruthAtStampsDir));
  for (const ConfigurationOutput& c : run.configurations) {
    writeTum(path(c.name + ".tum"), c.estimate);
    // the same association evaluateConfiguration scores with: evo reproduces the metrics from
    // this file and <config>.tum with Δt = 0
    writeTum(path(std::string(kGroundTruthAtStampsDir) + "/" + c.name + ".tum"),
             associate(run.ground_truth, c.estimate, options.association).reference);
    if (!c.radar_updates.empty())
      writeRadarUpdatesCsv(path(c.name + "_updates.csv"), c.radar_updates);
    if (!c.radar_extrinsic.empty()) {
      writeExtrinsicsCsv(path(c.name + "_extrinsics.csv"), c.radar_extrinsic);
      if (run.radar_extrinsic_truth) {
        writeExtrinsicErrorCsv(path(c.name + "_extrinsic_error.csv"),
                               extrinsicErrors(c.radar_extrinsic, *run.radar_extrinsic_truth));
      }
    }
    if (!c.covariance.empty()) {
      writeCovarianceCsv(path(c.name + "_covariance.csv"), c.covariance);
      writeNeesCsv(path(c.name + "_nees.csv"),
                   computeNees(run.ground_truth, c.estimate, c.covariance));
    }
    ConfigurationMetrics m = evaluateConfiguration(
        c.name, run.ground_truth, c.estimate, options, c.estimator_reported_divergence);
    m.ms_per_image = c.ms_per_image;
    m.ms_per_radar_scan = c.ms_per_radar_scan;
    m.rejected = c.rejected;
    metrics.configurations.push_back(m);
  }
  metrics.faults = run.faults;
  writeRunMetrics(path("metrics.json"), metrics);
  return metrics;
}

}  // namespace rvio::eval
