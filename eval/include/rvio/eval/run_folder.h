// Writing a run folder (DIR/<scenario>/): what `radvio run` produces, in the formats that
// tools/plot_run.py and `radvio table` read (docs/metrics.md, "Run folder").
//
//   groundtruth.tum                                   TUM, the ground truth as recorded (the
//                                                     simulator's groundtruth_rate_hz)
//   <config>.tum                                      TUM, the estimate at its output stamps
//   groundtruth_at_stamps/<config>.tum                TUM, the ground truth at exactly those
//                                                     stamps (association.h), what is scored
//   <config>_updates.csv   t,radar_points,doppler_inliers,speed     one row per radar update
//   <config>_extrinsics.csv, extrinsics_truth.csv     t,px,py,pz,qx,qy,qz,qw   (p_BR_B, q_BR)
//   <config>_extrinsic_error.csv   t,rotation_error_deg,translation_error_m   (when the truth is known)
//   <config>_covariance.csv, <config>_nees.csv        the estimator's covariance blocks and the
//                                                     NEES of position, attitude, velocity
//                                                     (consistency.h; when it reported them)
//   metrics.json                                      scored here with evaluateConfiguration
#pragma once

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rvio/eval/consistency.h"
#include "rvio/eval/run_metrics.h"

namespace rvio::eval {

struct RadarUpdateRecord {
  TimeNs t_ns = 0;
  int radar_points = 0;     ///< points in the scan given to the estimator
  int doppler_inliers = 0;  ///< points its Doppler update accepted
  double speed_mps = std::numeric_limits<double>::quiet_NaN();  ///< true speed; NaN: not written
};

struct ExtrinsicRecord {
  TimeNs t_ns = 0;
  Eigen::Vector3d p_BR_B = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_BR = Eigen::Quaterniond::Identity();
};

struct ConfigurationOutput {
  std::string name;  ///< rio, vio, radvio, rrxio
  Trajectory estimate;
  bool estimator_reported_divergence = false;
  std::optional<double> ms_per_image, ms_per_radar_scan;
  std::vector<RadarUpdateRecord> radar_updates;  ///< empty: no _updates.csv
  std::vector<ExtrinsicRecord> radar_extrinsic;  ///< empty: no _extrinsics.csv
  std::map<std::string, int64_t> rejected;  ///< the estimator's rejection counters (metrics.json)
  std::vector<CovarianceRecord> covariance;  ///< empty: no _covariance.csv, no _nees.csv
};

struct RunOutput {
  std::string scenario;
  Trajectory ground_truth;
  /// Path length of the noise-free simulated states (default: of ground_truth).
  std::optional<double> length_m;
  std::optional<double> duration_s, real_time_factor;
  std::string drift_variant = "final";  ///< "return_to_start" for the fog loops
  std::optional<ExtrinsicRecord> radar_extrinsic_truth;
  std::vector<ConfigurationOutput> configurations;
  std::map<std::string, int64_t> faults;  ///< what a fault injector did (metrics.json "faults")
  /// A recording's ground truth may start later or end earlier than the estimates: score the
  /// overlap and count what was left out (AssociationOptions::overlap_only).
  bool overlap_only = false;
};

/// Subfolder of a run folder holding the ground truth at each configuration's output stamps.
inline constexpr const char* kGroundTruthAtStampsDir = "groundtruth_at_stamps";

/// Writes every file of the run into `dir` (created), scores each configuration against the
/// ground truth and writes metrics.json; returns the metrics. Throws std::runtime_error naming a
/// file that cannot be written, std::invalid_argument for an estimate stamp without ground truth.
RunMetrics writeRunFolder(const std::string& dir,
                          const RunOutput& run,
                          EvaluationOptions options = {});

// ---- output folders (docs/run-folders.md) ----

/// The longest name of a run or dataset folder.
inline constexpr size_t kMaxFolderNameLength = 64;
/// "" when `name` may name a folder inside --out: 1..64 letters, digits, '_', '-' and '.', not
/// starting with '.' (so never "." or ".." and never a path); else what is wrong, with what is
/// allowed.
std::string folderNameProblem(const std::string& name);

/// The file listing what a program of ours wrote into an output folder.
inline constexpr const char* kManifestFile = "manifest.txt";

/// An output folder that cannot be claimed: its message names the folder and what to do.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a folder holds before a run claims it.
enum class FolderState {
  kEmpty,       ///< absent, or an empty folder
  kComplete,    ///< an earlier run of ours, finished: its manifest lists every file it wrote
  kIncomplete,  ///< a run of ours that did not finish (crashed or killed): all it holds is its own
  kForeign,     ///< files no run of ours listed (or a manifest.txt that is not ours)
};
FolderState folderState(const std::string& dir);
/// True when `dir` holds the complete output of a run (what a campaign does not fly again).
inline bool isCompleteOutputFolder(const std::string& dir) {
  return folderState(dir) == FolderState::kComplete;
}

/// A folder this process writes its output into (docs/run-folders.md). Claiming it takes an
/// exclusive lock on it (released when the object goes, or the process dies) and writes a
/// manifest saying "writing"; complete() lists every file then in the folder and marks it
/// complete, last. A claim
///   - creates an absent folder, takes an empty one;
///   - replaces an incomplete one of ours (a crashed run's: it was empty when that run began);
///   - refuses a complete one unless `force`, and with `force` removes exactly the files and
///     folders its manifest lists, after checking that the folder holds nothing else;
///   - refuses a folder holding anything no run of ours wrote, and one another process is writing.
class OutputFolder {
 public:
  /// Claims `parent`/`name`: `name` must pass folderNameProblem, and the folder must resolve
  /// (symbolic links followed) to a path inside `parent`. `what` names it in messages ("run
  /// folder"). Throws OutputFolderError.
  static OutputFolder inside(const std::string& parent, const std::string& name, bool force,
                             const std::string& what = "run folder");
  /// Claims `dir` itself (e.g. a dataset folder).
  static OutputFolder at(const std::string& dir, bool force, const std::string& what = "folder");

  OutputFolder(OutputFolder&& other) noexcept;
  OutputFolder& operator=(OutputFolder&&) = delete;
  ~OutputFolder();

  const std::string& path() const { return path_; }
  /// What the claim found (kIncomplete or kComplete: an earlier run was replaced).
  FolderState replaced() const { return replaced_; }
  /// Writes the manifest listing every file and folder now inside, marked complete (last).
  void complete();

 private:
  OutputFolder(std::string path, bool force, const std::string& what);
  std::string path_;
  int lock_fd_ = -1;
  FolderState replaced_ = FolderState::kEmpty;
};

void writeRadarUpdatesCsv(const std::string& path, const std::vector<RadarUpdateRecord>& rows);
void writeExtrinsicsCsv(const std::string& path, const std::vector<ExtrinsicRecord>& rows);

/// Error of an extrinsic estimate to the truth: the angle of q_true⁻¹ ⊗ q_est (degrees, in
/// [0, 180]) and |p_est − p_true| (m).
struct ExtrinsicError {
  TimeNs t_ns = 0;
  double rotation_deg = 0.0;
  double translation_m = 0.0;
};
std::vector<ExtrinsicError> extrinsicErrors(const std::vector<ExtrinsicRecord>& estimate,
                                            const ExtrinsicRecord& truth);
void writeExtrinsicErrorCsv(const std::string& path, const std::vector<ExtrinsicError>& rows);

}  // namespace rvio::eval
