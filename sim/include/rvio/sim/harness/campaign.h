// Campaigns: many flights as one experiment (docs/campaigns.md). `radvio suite` (scenarios),
// `radvio sweep` (one parameter's values) and the Monte Carlo (seeds) are all campaigns: a list of
// run specifications, each flown by its own `radvio run` process, resumable, then merged.
//
//   CampaignSpec spec = loadCampaignSpec("campaigns/forest_mc.yaml");   // or built in code
//   CampaignPlan plan = planCampaign(spec);          // validated run list, nothing written yet
//   CampaignLock lock(plan.out_dir);                 // a second campaign there is refused
//   writeCampaignPlan(plan);                         // runs.csv, one scenario file per run
//   runCampaign(plan, exe, options);                 // flies the runs that are not complete
//
// Monte Carlo (`seeds`): run i of a scenario (variant) gets the seed seed_base + i. The seed is
// the scenario's `seed` (sensor noise of IMU, camera and radar, the IMU's turn-on biases) and,
// through RandomStream(seed, "campaign.radar_mount_prior"), the radar mount prior error given to
// the estimators: the scenario's hand measurement plus N(0, σ²) per axis. The estimators start
// from zero IMU biases, so their bias prior error is minus the drawn turn-on bias; its σ is the
// IMU's turn-on bias σ (`priors:` may change it). Scene and trajectory stay fixed unless
// `scene_seeds` (then scene.seed = the seed too). Without `seeds` a run keeps its scenario's
// seed and priors: a one-run-per-scenario campaign flies exactly what `radvio run` flies.
//
// Resume: a run is complete when its run folder is (metrics.json, and a manifest.txt, where the
// program writes one, saying `state: complete`) and the campaign's marker `<out>/complete/<run>`
// (written by the runner after the run's process exited 0) holds a hash of the run's scenario
// text, the program and its arguments. Anything else, a crash, a kill, a changed scenario, a
// rebuilt radvio, is re-flown; `force` re-flies all. Nothing of the campaign's goes into a run
// folder: `radvio run` alone writes there (re-flying a folder with a manifest passes --force).
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "rvio/eval/campaign_results.h"
#include "rvio/sim/harness/sweep.h"

namespace rvio::sim {

/// The prior errors a Monte Carlo seed draws (docs/campaigns.md, "Monte Carlo").
struct CampaignPriors {
  double radar_mount_sigma_deg = 1.35;  ///< per axis, about the scenario's hand measurement
  std::optional<double> accelerometer_bias_sigma;  ///< m/s², replaces the IMU's turn-on σ
  std::optional<double> gyroscope_bias_sigma;      ///< rad/s, likewise
};

struct CampaignSweep {
  std::string parameter;            ///< dotted key path of the scenario, e.g. trajectory.speed_mps
  std::vector<std::string> values;  ///< in sweep order
  std::vector<std::pair<std::string, std::string>> fixed;  ///< path=value set in every variant
  std::string name;  ///< the variants' name prefix (default: <scenario name>_<last key>)
};

struct CampaignSpec {
  std::string name;                          ///< the campaign's (and default folder's) name
  std::string source_file;                   ///< "" when built in code
  std::vector<std::string> scenario_files;   ///< as given (resolved against the campaign file)
  std::vector<std::string> configurations = {"rio", "vio", "radvio", "rrxio"};
  std::optional<uint64_t> seeds;  ///< Monte Carlo: this many seeds per scenario (variant)
  uint64_t seed_base = 1;         ///< the first seed
  std::optional<uint64_t> seed;   ///< without seeds: replaces every scenario's seed (--seed)
  bool scene_seeds = false;       ///< the seed also draws the scene
  std::optional<CampaignSweep> sweep;
  CampaignPriors priors;
  std::optional<double> duration_s;  ///< crop every flight
  std::string out;                   ///< default runs/campaigns/<name>
  std::string runs_subdir = "runs";  ///< run folders in out/<runs_subdir>/ ("" for suite's layout)
};

/// One run of a campaign (a row of runs.csv).
struct CampaignRunSpec {
  int index = 0;              ///< 0..n-1, `--only K`
  std::string scenario;       ///< the scenario's name (the results-table row)
  std::string variant;        ///< "" or the sweep's "<last key>=<value>", e.g. speed_mps=4
  uint64_t seed = 0;          ///< the run's noise seed
  std::string name;           ///< the run's scenario name = its run folder's name
  std::string run_dir;        ///< out/<runs_subdir>/<name>
  std::string scenario_file;  ///< out/scenarios/<name>.yaml, written by writeCampaignPlan
  std::string scenario_yaml;  ///< that file's text (validated)
  std::string config_yaml;    ///< its config: the effective scenario and every draw
  std::string source_file;    ///< the scenario file it derives from (for expected outcomes)
};

struct CampaignPlan {
  CampaignSpec spec;
  std::string out_dir;
  std::vector<CampaignRunSpec> runs;
};

/// Loads and validates a campaign file (rvio::config: unknown keys, zero seeds, a seed range past
/// 2^64 - 1, a scenario that fails to load, ... each naming file, line and key). Throws
/// config::ConfigError listing every problem.
CampaignSpec loadCampaignSpec(const std::string& path);
/// The same from YAML text; `label` names it in messages, relative scenario paths resolve
/// against `base_dir`.
CampaignSpec parseCampaignSpec(const std::string& yaml_text, const std::string& label,
                               const std::string& base_dir = ".");

/// "" when seeds `seed_base`, ..., `seed_base + seeds - 1` are all allowed (at least one, no
/// uint64 overflow), else what is wrong (for the campaign file and --seeds/--seed-base).
std::string checkSeedRange(uint64_t seeds, uint64_t seed_base);

/// The sweep of `spec` (which has one) on one of its scenario files.
SweepSpec sweepSpecFor(const CampaignSpec& spec, const std::string& scenario_file);

/// The validated run list: scenario x sweep value x seed, in that nesting. Throws
/// config::ConfigError naming the campaign file and key when a scenario, a seed range or a
/// variant is refused (or SweepError for a bad sweep built in code); nothing is written.
CampaignPlan planCampaign(const CampaignSpec& spec);

/// Writes out_dir/runs.csv (index,scenario,variant,seed,run_dir,scenario_file) and the scenario
/// file of every run (`only`: of that run alone), each to a temporary name, then renamed.
void writeCampaignPlan(const CampaignPlan& plan, std::optional<int> only = std::nullopt);

/// The runs of `plan` as the campaign statistics read them (rvio/eval/campaign_results.h).
std::vector<eval::CampaignRun> campaignRuns(const CampaignPlan& plan);

/// The run list of runs.csv text (for tests and other executors). Throws std::runtime_error
/// naming the line of a malformed row.
std::vector<CampaignRunSpec> parseRunsCsv(const std::string& text, const std::string& label);

/// What a completed run must have been flown with besides its scenario text: the program (its
/// path, size and modification time: a rebuilt radvio re-flies) and the `radvio run` arguments.
std::string campaignFingerprint(const std::string& exe, const std::vector<std::string>& run_args);

/// True when `run`'s folder is complete and the campaign's marker of it (in `out_dir`) is for
/// exactly its scenario text and `fingerprint`.
bool runComplete(const std::string& out_dir, const CampaignRunSpec& run,
                 const std::string& fingerprint);
/// The campaign's completion marker of a run: out_dir/complete/<run name>.
std::string runMarkerFile(const std::string& out_dir, const CampaignRunSpec& run);
/// The run's config (effective scenario, then the draws): out_dir/configs/<run name>.yaml.
std::string runConfigFile(const std::string& out_dir, const CampaignRunSpec& run);

/// An exclusive lock on out_dir/campaign.lock (flock: released when the process ends, however it
/// ends, so a stale file of a dead process never blocks). With `only`, a shared lock on the
/// campaign and an exclusive one on that run: array tasks of one campaign run side by side, a
/// whole campaign and a task do not. Throws std::runtime_error naming the folder and the holder's
/// pid when it is taken.
class CampaignLock {
 public:
  explicit CampaignLock(const std::string& out_dir, std::optional<int> only = std::nullopt);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int campaign_fd_ = -1, run_fd_ = -1;
};

struct CampaignRunOptions {
  std::vector<std::string> run_args;  ///< passed to every `radvio run` (--configs, ...)
  int jobs_at_once = 2;
  bool force = false;           ///< re-fly complete runs too
  std::optional<int> only;      ///< fly this run alone
  std::FILE* out = stdout;      ///< progress display
};

struct CampaignRunStatus {
  int index = 0;
  std::string name;
  bool skipped = false;  ///< complete already, not flown
  int exit_code = 0;     ///< of its `radvio run` (0 when skipped)
  std::string log_file;
};

struct CampaignOutcome {
  std::vector<CampaignRunStatus> runs;  ///< the runs considered (all, or `only`)
  int flown = 0, skipped = 0, failed = 0;
  double wall_s = 0;
  bool interrupted = false;  ///< SIGINT/SIGTERM: the children were stopped, their runs incomplete
};

/// Takes the CampaignLock, writes the plan, runs runCampaign and prints one line per run that
/// failed (with its log) and a summary line. What `radvio campaign`, suite and sweep share.
CampaignOutcome flyCampaign(const CampaignPlan& plan, const std::string& exe,
                            const CampaignRunOptions& options);

/// Flies every run of `plan` that is not complete (or all with `force`), `jobs_at_once` at a
/// time, as `exe run <scenario_file> --out <run parent> <run_args>` with one progress display;
/// writes each run's config before and its marker after a successful flight. The caller holds
/// the CampaignLock and has written the plan.
CampaignOutcome runCampaign(const CampaignPlan& plan, const std::string& exe,
                            const CampaignRunOptions& options);

}  // namespace rvio::sim
