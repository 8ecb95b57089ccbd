// Stress sweeps (`radvio sweep`): one scenario flown many times with one parameter changed, every
// configuration scored at every value, a table and a plot of the metric against the parameter.
//
//   SweepSpec spec{"scenarios/field1.yaml", "trajectory.speed_mps", {"2", "4", "6"}};
//   spec.duration_s = 40;                               // crop every flight (minutes, not hours)
//   std::vector<SweepVariant> v = makeSweepVariants(spec);   // validated, or SweepError
//   ... write v[i].yaml to files, fly them (run_jobs.h) ...
//   writeSweepTable(spec, collectSweepPoints(v, runs_dir, configs), configs, out_dir);
//
// A variant is the base file's YAML with `parameter` set to the value (a dotted key path; missing
// sections on the way are created, so `sensors.camera.fog.visibility_m` works on a file without
// fog), the `fixed` settings applied, `duration_s` replaced by the crop, `expected:` removed (its
// bounds are for the whole flight) and `name` set to `<sweep name>_<value>`. Every variant is then
// loaded by the scenario loader, so a wrong key path or value gets the loader's message: which
// key, what is allowed.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rvio::sim {

/// A bad sweep: every problem, one per line.
class SweepError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct SweepSpec {
  std::string base_file;
  std::string parameter;            ///< dotted key path, e.g. trajectory.speed_mps
  std::vector<std::string> values;  ///< YAML scalars, in sweep order
  std::vector<std::pair<std::string, std::string>> fixed;  ///< path=value set in every variant
  std::optional<double> duration_s;  ///< the flight of every variant (crop)
  std::string name;                  ///< default: <base name>_<last key of parameter>
};

struct SweepVariant {
  std::string value;  ///< as given
  std::string name;   ///< the variant's scenario name (its run folder)
  std::string yaml;   ///< the complete variant scenario file
};

/// "2,4,6" -> {"2", "4", "6"}; throws SweepError for an empty list, an empty or repeated value.
std::vector<std::string> splitSweepValues(const std::string& list);
/// "a.b=1,c.d=off" -> {{"a.b", "1"}, {"c.d", "off"}}; throws SweepError naming a malformed item.
std::vector<std::pair<std::string, std::string>> splitSweepSettings(const std::string& list);

/// The sweep's name (spec.name or its default).
std::string sweepName(const SweepSpec& spec);

/// The validated variants, one per value. Throws SweepError listing every problem (bad key path,
/// a section where a value is needed or the reverse, a value the scenario loader rejects);
/// config::ConfigError if the base file itself is not a valid scenario.
std::vector<SweepVariant> makeSweepVariants(const SweepSpec& spec);

/// The sweeps of docs/sweeps-and-faults.md, runnable by name (`radvio sweep --preset speed`).
struct SweepPreset {
  std::string name, description;
  SweepSpec spec;  ///< base_file relative to the source tree
};
const std::vector<SweepPreset>& sweepPresets();
/// Throws SweepError listing the known names.
const SweepPreset& sweepPreset(const std::string& name);

/// One cell of the sweep: a configuration at a value.
struct SweepPoint {
  std::string value, configuration;
  std::string status;  ///< ok | failed | no result (the run produced no metrics.json)
  std::string reason;  ///< why it failed
  std::optional<double> ape_m, rpe10_m, drift_cm_per_m;
  std::optional<double> radar_points_per_scan, radar_inliers_per_scan;  ///< means over the run
};

/// Reads each variant's run folder `runs_dir/<name>/` (metrics.json, <config>_updates.csv).
std::vector<SweepPoint> collectSweepPoints(const std::vector<SweepVariant>& variants,
                                           const std::string& runs_dir,
                                           const std::vector<std::string>& configurations);

/// The points of several seeds (each collectSweepPoints' result for the same variants) as one
/// point per value and configuration: status ok if any seed is ok, each metric the mean over the
/// ok seeds, the reason "k/N seeds failed: ..." when some failed. One seed: its points unchanged.
std::vector<SweepPoint> meanOverSeeds(const std::vector<std::vector<SweepPoint>>& per_seed);

struct SweepTable {
  std::string markdown, csv;
};
/// Writes out_dir/sweep.md (a table per metric, rows = values, columns = configurations, ×
/// failed) and out_dir/sweep.csv (header value,configuration,status,ape_m,rpe10_m,
/// drift_cm_per_m,radar_points_per_scan,radar_inliers_per_scan,reason; empty = not computable).
SweepTable writeSweepTable(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                           const std::vector<std::string>& configurations,
                           const std::string& out_dir);

}  // namespace rvio::sim
