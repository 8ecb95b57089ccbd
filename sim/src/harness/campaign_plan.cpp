// The run list of a campaign: scenario x sweep value x seed, each run's scenario text (the draws
// of its seed applied) validated by the scenario loader, and runs.csv.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "rvio/config/yaml_config.h"
#include "rvio/core/random.h"
#include "rvio/sensors/imu/imu_model.h"
#include "rvio/sim/harness/campaign.h"
#include "rvio/sim/harness/scenario.h"

namespace rvio::sim {

namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Six decimals: the value flown is exactly the value written.
std::string fixed6(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", x);
  return buf;
}

YAML::Node flowVector(const Eigen::Vector3d& v) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) seq.push_back(fixed6(v[i]));
  seq.SetStyle(YAML::EmitterStyle::Flow);
  return seq;
}

std::string vectorText(const Eigen::Vector3d& v, const char* format) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, v.x(), v.y(), v.z());
  return buf;
}

// A section of `root` to write into (created when absent).
YAML::Node section(YAML::Node root, const std::string& key) {
  if (!root[key] || !root[key].IsMap()) root[key] = YAML::Node(YAML::NodeType::Map);
  return root[key];
}

[[noreturn]] void refuse(const CampaignSpec& spec, const std::string& key, const std::string& what) {
  throw config::ConfigError({config::Issue{spec.source_file.empty() ? "campaign" : spec.source_file,
                                           0, 0, key, what}});
}

// One scenario (or sweep variant) before the seeds: its text, name and where relative scene files
// resolve.
struct BaseRun {
  std::string source_file, scenario, variant, name, yaml, base_dir;
  bool derived = false;  ///< yaml differs from the source file's text
};

std::vector<BaseRun> baseRuns(const CampaignSpec& spec, const std::string& file) {
  BaseRun b;
  b.source_file = file;
  b.base_dir = fs::absolute(fs::path(file)).parent_path().string();
  const Scenario s = loadScenario(file);
  b.scenario = s.name;
  if (!spec.sweep) {
    b.name = s.name;
    b.yaml = readText(file);
    return {b};
  }
  std::vector<BaseRun> out;
  const std::string last_key = spec.sweep->parameter.substr(spec.sweep->parameter.rfind('.') + 1);
  for (const SweepVariant& v : makeSweepVariants(sweepSpecFor(spec, file))) {
    BaseRun r = b;
    r.variant = last_key + "=" + v.value;
    r.name = v.name;
    r.yaml = v.yaml;
    r.derived = true;
    out.push_back(r);
  }
  return out;
}

// The draws of seed `seed` written into `root` (scenario YAML) and into `drawn` (the same
// scenario, parsed); returns the config.yaml document listing them.
std::string applyDraws(const CampaignSpec& spec, const Scenario& base, uint64_t seed,
                       YAML::Node root, Scenario& drawn) {
  root["seed"] = seed;
  drawn.seed = seed;
  if (spec.scene_seeds && root["scene"].IsMap() && root["scene"]["type"]) {
    root["scene"]["seed"] = seed;  // a generated scene; a scene file has no seed
  }
  const RandomStream stream(seed, "campaign.radar_mount_prior");
  const Eigen::Vector3d noise(stream.normal(0, 0), stream.normal(0, 1), stream.normal(0, 2));
  const Eigen::Vector3d hand = base.estimator.radar_rotation_prior_error_deg;
  Eigen::Vector3d prior = hand + spec.priors.radar_mount_sigma_deg * noise;
  for (int i = 0; i < 3; ++i) prior[i] = std::stod(fixed6(prior[i]));
  section(root, "estimator")["radar_rotation_prior_error_deg"] = flowVector(prior);
  drawn.estimator.radar_rotation_prior_error_deg = prior;
  sensors::ImuParams imu = base.sensors.imu;
  YAML::Node imu_node = section(section(root, "sensors"), "imu");
  if (spec.priors.accelerometer_bias_sigma) {
    imu.accelerometer_turn_on_bias = *spec.priors.accelerometer_bias_sigma;
    imu_node["accelerometer_turn_on_bias"] = imu.accelerometer_turn_on_bias;
  }
  if (spec.priors.gyroscope_bias_sigma) {
    imu.gyroscope_turn_on_bias = *spec.priors.gyroscope_bias_sigma;
    imu_node["gyroscope_turn_on_bias"] = imu.gyroscope_turn_on_bias;
  }
  drawn.sensors.imu = imu;
  // the IMU model draws its turn-on biases from the seed: the same draw, to write it down
  const sensors::ImuNoiseModel model(imu, seed);
  std::ostringstream d;
  d << "# The Monte Carlo draws of this run (radvio campaign; docs/campaigns.md). Draws are a\n"
       "# function of the seed alone; the estimators start from zero IMU biases, so their bias\n"
       "# prior error is minus the turn-on bias.\n"
    << "campaign_draws:\n"
    << "  seed: " << seed << "\n"
    << "  scene_seed: " << (spec.scene_seeds ? std::to_string(seed) : "fixed") << "\n"
    << "  radar_rotation_prior_error_deg: " << vectorText(prior, "[%.6f, %.6f, %.6f]") << "\n"
    << "  radar_rotation_prior_hand_measurement_deg: " << vectorText(hand, "[%.6f, %.6f, %.6f]")
    << "\n"
    << "  radar_mount_sigma_deg: " << spec.priors.radar_mount_sigma_deg << "\n"
    << "  accelerometer_turn_on_bias_m_s2: "
    << vectorText(model.accelerometerBias(), "[%.9g, %.9g, %.9g]") << "\n"
    << "  gyroscope_turn_on_bias_rad_s: "
    << vectorText(model.gyroscopeBias(), "[%.9g, %.9g, %.9g]") << "\n"
    << "  accelerometer_bias_sigma_m_s2: " << imu.accelerometer_turn_on_bias << "\n"
    << "  gyroscope_bias_sigma_rad_s: " << imu.gyroscope_turn_on_bias << "\n";
  return d.str();
}

// Run `index`: `b` (parsed: `base`) with the seed's draws. The scenario loader validates the text
// of every run, except that a Monte Carlo run with a fixed scene (the scene generator is the slow
// part of loading) is checked key by key: what the draws change.
CampaignRunSpec makeRun(const CampaignSpec& spec, const std::string& out_dir, const BaseRun& b,
                        const Scenario& base, std::optional<uint64_t> mc_seed, int index) {
  const std::string label = b.source_file + " (run " + std::to_string(index) + " of campaign " +
                            spec.name + ")";
  CampaignRunSpec run;
  run.index = index;
  run.scenario = b.scenario;
  run.variant = b.variant;
  run.source_file = b.source_file;
  run.seed = mc_seed ? *mc_seed : spec.seed.value_or(base.seed);
  run.name = mc_seed ? b.name + "_s" + std::to_string(*mc_seed) : b.name;
  const bool edit = mc_seed || spec.seed || (spec.duration_s && !spec.sweep);
  std::string draws;
  Scenario effective = base;
  effective.name = run.name;
  run.scenario_file = (fs::path(out_dir) / "scenarios" / (run.name + ".yaml")).string();
  if (!edit && !b.derived) {  // the scenario file itself, as `radvio run` would fly it
    run.scenario_file = b.source_file;
    run.scenario_yaml = b.yaml;
  } else if (!edit) {
    run.scenario_yaml = b.yaml;
  } else {
    YAML::Node root = YAML::Load(b.yaml);
    root["name"] = run.name;
    if (spec.seed) root["seed"] = *spec.seed;
    if (spec.duration_s && !spec.sweep) root["duration_s"] = *spec.duration_s;
    YAML::Node scene = root["scene"];
    if (!b.derived && scene.IsMap() && scene["file"] && scene["file"].IsScalar() &&
        fs::path(scene["file"].Scalar()).is_relative()) {  // the run's file lives elsewhere
      scene["file"] = (fs::path(b.base_dir) / scene["file"].Scalar()).lexically_normal().string();
    }
    if (mc_seed) draws = applyDraws(spec, base, *mc_seed, root, effective);
    YAML::Emitter e;
    e.SetDoublePrecision(15);
    e << root;
    run.scenario_yaml = "# run " + std::to_string(index) + " of campaign " + spec.name + ": " +
                        b.source_file + (b.variant.empty() ? "" : ", " + b.variant) +
                        (mc_seed ? ", seed " + std::to_string(*mc_seed) : "") + "\n" + e.c_str() +
                        "\n";
  }
  if (edit && (!mc_seed || spec.scene_seeds)) {
    effective = parseScenario(run.scenario_yaml, label, b.base_dir);
  } else if (mc_seed) {
    if (spec.duration_s && !spec.sweep) effective.duration_s = *spec.duration_s;
    const std::string problem =
        checkRotationPriorError(effective.estimator.radar_rotation_prior_error_deg);
    if (!problem.empty()) {
      refuse(spec, "priors.radar_mount_sigma_deg",
             label + ": the drawn estimator.radar_rotation_prior_error_deg must be " + problem);
    }
  }
  run.config_yaml = "# The effective scenario of this run (radvio campaign); it loads as a "
                    "scenario file.\n" +
                    scenarioToYaml(effective) + (draws.empty() ? "" : "---\n" + draws);
  const fs::path runs = spec.runs_subdir.empty() ? fs::path(out_dir) : fs::path(out_dir) / spec.runs_subdir;
  run.run_dir = (runs / run.name).string();
  return run;
}

void writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << text;
    if (!out.flush()) throw std::runtime_error(path + ": cannot be written");
  }
  fs::rename(tmp, path);
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The fields of one CSV line (RFC 4180 quoting, no line breaks inside a field).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

constexpr const char* kRunsCsvHeader = "index,scenario,variant,seed,run_dir,scenario_file";

}  // namespace

CampaignPlan planCampaign(const CampaignSpec& spec) {
  CampaignPlan plan;
  plan.spec = spec;
  plan.out_dir = spec.out.empty() ? "runs/campaigns/" + spec.name : spec.out;
  if (spec.scenario_files.empty()) refuse(spec, "scenarios", "no scenario files");
  if (spec.seeds) {
    const std::string problem = checkSeedRange(*spec.seeds, spec.seed_base);
    if (!problem.empty()) refuse(spec, "seeds", problem);
  }
  std::set<std::string> names;
  for (const std::string& file : spec.scenario_files) {
    for (const BaseRun& b : baseRuns(spec, file)) {
      const Scenario base = parseScenario(b.yaml, b.source_file, b.base_dir);
      const uint64_t n = spec.seeds.value_or(1);
      for (uint64_t i = 0; i < n; ++i) {
        std::optional<uint64_t> seed;
        if (spec.seeds) seed = spec.seed_base + i;
        CampaignRunSpec run =
            makeRun(spec, plan.out_dir, b, base, seed, static_cast<int>(plan.runs.size()));
        if (!names.insert(run.name).second) {
          refuse(spec, "scenarios", file + " gives the run name '" + run.name +
                                        "' a run before it has (two scenarios of one name)");
        }
        plan.runs.push_back(std::move(run));
      }
    }
  }
  return plan;
}

void writeCampaignPlan(const CampaignPlan& plan, std::optional<int> only) {
  fs::create_directories(fs::path(plan.out_dir) / "scenarios");
  std::ostringstream csv;
  csv << kRunsCsvHeader << "\n";
  for (const CampaignRunSpec& r : plan.runs) {
    csv << r.index << "," << csvField(r.scenario) << "," << csvField(r.variant) << "," << r.seed
        << "," << csvField(r.run_dir) << "," << csvField(r.scenario_file) << "\n";
    if (only && r.index != *only) continue;
    if (r.scenario_file != r.source_file) writeAtomically(r.scenario_file, r.scenario_yaml);
  }
  writeAtomically((fs::path(plan.out_dir) / "runs.csv").string(), csv.str());
}

std::vector<eval::CampaignRun> campaignRuns(const CampaignPlan& plan) {
  std::vector<eval::CampaignRun> out;
  for (const CampaignRunSpec& r : plan.runs) {
    out.push_back(eval::CampaignRun{r.index, r.scenario, r.variant, r.seed, r.run_dir});
  }
  return out;
}

std::vector<CampaignRunSpec> parseRunsCsv(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kRunsCsvHeader) {
    throw std::runtime_error(label + ": line 1: expected the header '" +
                             std::string(kRunsCsvHeader) + "'");
  }
  std::vector<CampaignRunSpec> runs;
  for (int n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> f = csvFields(line);
    CampaignRunSpec r;
    try {
      if (f.size() != 6) throw std::invalid_argument("6 fields");
      size_t end = 0;
      r.index = std::stoi(f[0], &end);
      if (end != f[0].size() || r.index != static_cast<int>(runs.size())) {
        throw std::invalid_argument("index");
      }
      if (f[3].empty() || f[3][0] == '-') throw std::invalid_argument("seed");
      r.seed = std::stoull(f[3], &end);
      if (end != f[3].size()) throw std::invalid_argument("seed");
    } catch (const std::exception&) {
      throw std::runtime_error(label + ": line " + std::to_string(n) + ": expected " +
                               std::to_string(runs.size()) + ",scenario,variant,seed,run_dir," +
                               "scenario_file, got '" + line + "'");
    }
    r.scenario = f[1];
    r.variant = f[2];
    r.run_dir = f[4];
    r.scenario_file = f[5];
    r.name = fs::path(r.run_dir).filename().string();
    runs.push_back(r);
  }
  return runs;
}

}  // namespace rvio::sim
