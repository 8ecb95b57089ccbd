#include "rvio/sim/pipeline/run_pipeline.h"

#include <algorithm>
#include <stdexcept>

#include "rvio/eval/results_table.h"

namespace rvio::sim {

RunPipeline::RunPipeline(const std::vector<std::string>& configurations,
                         const DatasetCalibration& calibration,
                         const EstimatorSettings& settings, int worker_threads)
    : fan_(worker_threads) {
  for (const std::string& name : configurations) {
    for (const Entry& e : entries_) {
      if (e.name == name) throw std::invalid_argument("configuration '" + name + "' given twice");
    }
    const auto& known = knownConfigurationNames();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      makeConfigurationRun(name, calibration);  // throws std::invalid_argument listing the names
    }
    Entry e;
    e.name = name;
    try {
      e.run = makeConfigurationRun(name, calibration, settings);
    } catch (const std::exception& ex) {
      e.build_failure = ex.what();
    }
    entries_.push_back(std::move(e));
  }
  // the vision configurations see the same images: one pyramid (and FAST corners) per image
  const auto pyramids = std::make_shared<SharedPyramids>();
  for (Entry& e : entries_) {
    if (!e.run) continue;
    e.run->sharePyramids(pyramids);
    fan_.add(e.name, e.run.get());
  }
}

RunPipeline::~RunPipeline() = default;

void RunPipeline::saveFeatureImages(const std::string& run_dir) {
  for (Entry& e : entries_) {
    if (e.run) e.run->saveFeatureImages(run_dir + "/features/" + e.name);
  }
}

void RunPipeline::addPassenger(const std::string& name, MessageSink* sink) { fan_.add(name, sink); }

std::string RunPipeline::failureOf(const std::string& configuration) const {
  for (const Entry& e : entries_) {
    if (e.name != configuration) continue;
    if (!e.run) return e.build_failure;
    const SinkStats& s = fan_.stats(configuration);
    return s.failed ? s.failure : "";
  }
  throw std::out_of_range("no configuration '" + configuration + "' in this run");
}

std::vector<eval::ConfigurationOutput> RunPipeline::outputs() const {
  if (fan_.running()) throw std::logic_error("RunPipeline::outputs() before finish()");
  std::vector<eval::ConfigurationOutput> out;
  for (const Entry& e : entries_) {
    eval::ConfigurationOutput o;
    if (e.run) {
      o = e.run->output();
      const SinkStats& s = fan_.stats(e.name);
      if (s.images) o.ms_per_image = s.msPerImage();
      if (s.radar_scans) o.ms_per_radar_scan = s.msPerRadarScan();
    }
    o.name = e.name;
    out.push_back(std::move(o));
  }
  return out;
}

eval::RunMetrics writeRunResults(const std::string& dir, eval::RunOutput run,
                                 const RunPipeline& pipeline) {
  run.configurations = pipeline.outputs();
  eval::RunMetrics metrics = eval::writeRunFolder(dir, run);
  bool changed = false;
  for (eval::ConfigurationMetrics& m : metrics.configurations) {
    const std::string reason = pipeline.failureOf(m.name);
    if (reason.empty()) continue;
    m.failed = true;
    m.failure_reason = reason;
    changed = true;
  }
  if (changed) eval::writeRunMetrics(dir + "/metrics.json", metrics);
  // the paper's table for this one sequence (the suite writes it for all of them)
  eval::writeResultsTable({metrics}, dir);
  return metrics;
}

eval::Trajectory groundTruthTrajectory(const std::vector<GroundTruthState>& states) {
  eval::Trajectory t;
  t.reserve(states.size());
  for (const GroundTruthState& s : states) {
    eval::StampedPose p;
    p.t_ns = s.t_ns;
    p.p_IB_I = s.p_IB_I;
    p.q_IB = s.q_IB;
    t.push_back(p);
  }
  return t;
}

}  // namespace rvio::sim
