// Campaign files: read through rvio::config, every problem named with its line and key, and every
// scenario (and sweep variant) loaded before anything flies.
#include <filesystem>
#include <limits>
#include <regex>

#include "rvio/config/yaml_config.h"
#include "rvio/sim/harness/campaign.h"
#include "rvio/sim/harness/scenario.h"
#include "rvio/sim/harness/sweep.h"
#include "rvio/sim/pipeline/configuration_run.h"

namespace rvio::sim {

namespace {

namespace fs = std::filesystem;

constexpr uint64_t kMaxSeeds = 100000;

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The first line of a loader's message, without the file name it repeats.
std::string firstProblem(const config::ConfigError& e) {
  if (e.issues().empty()) return e.what();
  const config::Issue& i = e.issues().front();
  std::string s = (i.line > 0 ? "line " + std::to_string(i.line) + ": " : "") +
                  (i.key.empty() ? "" : "'" + i.key + "' ") + i.message;
  if (e.issues().size() > 1) s += " (and " + std::to_string(e.issues().size() - 1) + " more)";
  return s;
}

void readSweep(config::MapReader& r, CampaignSpec& spec) {
  if (!r.present()) return;
  CampaignSweep sweep;
  r.required("param", sweep.parameter);
  if (r.required("values", sweep.values)) {
    if (sweep.values.empty()) r.fail("values", "must list at least one value");
    for (size_t i = 0; i < sweep.values.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        if (sweep.values[i] == sweep.values[j]) {
          r.fail("values", "'" + sweep.values[i] + "' is given twice");
        }
      }
    }
  }
  const YAML::Node set = r.raw("set");
  if (set && !set.IsMap()) {
    r.diagnostics().add(set, r.path() + ".set", "must be a map of key.path: value");
  } else if (set) {
    for (const auto& kv : set) {
      if (!kv.second.IsScalar()) {
        r.diagnostics().add(kv.second, r.path() + ".set." + kv.first.Scalar(),
                            "must be a single value");
        continue;
      }
      sweep.fixed.emplace_back(kv.first.Scalar(), kv.second.Scalar());
    }
  }
  r.optional("name", sweep.name);
  r.finish();
  spec.sweep = sweep;
}

void readPriors(config::MapReader& r, CampaignPriors& p) {
  r.optional("radar_mount_sigma_deg", p.radar_mount_sigma_deg, config::range(0.0, 45.0));
  double sigma = 0;
  if (r.optional("accelerometer_bias_sigma", sigma, config::range(0.0, 10.0))) {
    p.accelerometer_bias_sigma = sigma;
  }
  if (r.optional("gyroscope_bias_sigma", sigma, config::range(0.0, 1.0))) {
    p.gyroscope_bias_sigma = sigma;
  }
  r.finish();
}

CampaignSpec readCampaign(const YAML::Node& root, config::Diagnostics& diag,
                          const std::string& base_dir, const std::string& default_name) {
  CampaignSpec spec;
  spec.name = default_name;
  if (!root.IsDefined() || root.IsNull()) return spec;  // the load reported it
  config::MapReader r(root, "", diag);
  if (r.optional("name", spec.name) && !std::regex_match(spec.name, std::regex("[A-Za-z0-9_.-]+"))) {
    r.fail("name", "must be a folder name of letters, digits, '_', '-' or '.', got '" + spec.name +
                       "'");
  }
  const YAML::Node scenarios = r.raw("scenarios");
  if (!scenarios) {
    r.fail("scenarios", "is required: a list of scenario files");
  } else if (!scenarios.IsSequence() || scenarios.size() == 0) {
    diag.add(scenarios, "scenarios", "must be a non-empty list of scenario files");
  } else {
    for (size_t i = 0; i < scenarios.size(); ++i) {
      const std::string key = "scenarios[" + std::to_string(i) + "]";
      if (!scenarios[i].IsScalar()) {
        diag.add(scenarios[i], key, "must be a scenario file name");
        continue;
      }
      const fs::path p(scenarios[i].Scalar());
      spec.scenario_files.push_back(p.is_absolute() ? p.string()
                                                    : (fs::path(base_dir) / p).lexically_normal().string());
    }
  }
  const auto& known = knownConfigurationNames();
  if (r.optional("configurations", spec.configurations)) {
    if (spec.configurations.empty()) r.fail("configurations", "must name at least one");
    for (size_t i = 0; i < spec.configurations.size(); ++i) {
      const std::string& c = spec.configurations[i];
      if (std::find(known.begin(), known.end(), c) == known.end()) {
        r.fail("configurations", "unknown configuration '" + c + "' (allowed: " + joinNames(known) +
                                     ")");
      } else if (std::find(spec.configurations.begin(), spec.configurations.begin() + i, c) !=
                 spec.configurations.begin() + i) {
        r.fail("configurations", "'" + c + "' is given twice");
      }
    }
  }
  uint64_t seeds = 0;
  if (r.optional("seeds", seeds)) {
    if (seeds == 0 || seeds > kMaxSeeds) {
      r.fail("seeds", "must be an integer from 1 to " + std::to_string(kMaxSeeds) + ", got " +
                          std::to_string(seeds));
    } else {
      spec.seeds = seeds;
    }
  }
  r.optional("seed_base", spec.seed_base);
  const std::string range = checkSeedRange(spec.seeds.value_or(1), spec.seed_base);
  if (spec.seeds && !range.empty()) r.fail("seed_base", range);
  r.optional("scene_seeds", spec.scene_seeds);
  if (spec.scene_seeds && !spec.seeds) r.fail("scene_seeds", "needs seeds (a Monte Carlo)");
  double duration = 0;
  if (r.optional("duration_s", duration, config::range(0.001, 86400.0))) spec.duration_s = duration;
  if (r.optional("out", spec.out) && fs::path(spec.out).is_relative()) {
    // relative to where radvio runs, like --out: kept as written
  }
  config::MapReader sweep = r.map("sweep");
  readSweep(sweep, spec);
  config::MapReader priors = r.map("priors");
  readPriors(priors, spec.priors);
  if (priors.present() && !spec.seeds) r.fail("priors", "draws need seeds (a Monte Carlo)");
  r.finish();
  if (!diag.ok()) return spec;

  // every scenario (and each of its sweep variants) loads, or the campaign is refused here
  for (size_t i = 0; i < spec.scenario_files.size(); ++i) {
    const std::string key = "scenarios[" + std::to_string(i) + "]";
    try {
      loadScenario(spec.scenario_files[i]);
    } catch (const config::ConfigError& e) {
      diag.add(scenarios[i], key, "'" + spec.scenario_files[i] + "' does not load: " +
                                      firstProblem(e));
      continue;
    }
    if (!spec.sweep) continue;
    try {
      makeSweepVariants(sweepSpecFor(spec, spec.scenario_files[i]));
    } catch (const SweepError& e) {
      diag.add(root["sweep"], "sweep", "on " + spec.scenario_files[i] + ": " + e.what());
    }
  }
  return spec;
}

}  // namespace

std::string checkSeedRange(uint64_t seeds, uint64_t seed_base) {
  if (seeds == 0) return "zero seeds: a campaign flies at least one";
  if (seeds - 1 > std::numeric_limits<uint64_t>::max() - seed_base) {
    return "the seeds " + std::to_string(seed_base) + " .. " + std::to_string(seed_base) + " + " +
           std::to_string(seeds - 1) + " pass 2^64 - 1 (" +
           std::to_string(std::numeric_limits<uint64_t>::max()) + ")";
  }
  return "";
}

SweepSpec sweepSpecFor(const CampaignSpec& spec, const std::string& scenario_file) {
  SweepSpec s;
  s.base_file = scenario_file;
  s.parameter = spec.sweep->parameter;
  s.values = spec.sweep->values;
  s.fixed = spec.sweep->fixed;
  s.duration_s = spec.duration_s;
  s.name = spec.sweep->name;
  return s;
}

CampaignSpec parseCampaignSpec(const std::string& text, const std::string& label,
                               const std::string& base_dir) {
  config::Diagnostics diag(label);
  const YAML::Node root = config::parseYamlString(text, diag);
  CampaignSpec spec = readCampaign(root, diag, base_dir, fs::path(label).stem().string());
  diag.throwIfAny();
  return spec;
}

CampaignSpec loadCampaignSpec(const std::string& path) {
  config::Diagnostics diag(path);
  const YAML::Node root = config::loadYamlFile(path, diag);
  const std::string base = fs::path(path).parent_path().string();
  CampaignSpec spec =
      readCampaign(root, diag, base.empty() ? "." : base, fs::path(path).stem().string());
  diag.throwIfAny();
  spec.source_file = path;
  return spec;
}

}  // namespace rvio::sim
