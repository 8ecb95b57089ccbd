#include "rvio/eval/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <stdexcept>

#include "rvio/eval/drift.h"

namespace rvio::eval {
namespace {

namespace fs = std::filesystem;

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open(const std::string& path) {
  File f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot be written");
  return f;
}

void close(File f, const std::string& path) {
  if (std::fclose(f.release()) != 0) throw std::runtime_error(path + ": write failed");
}

// ---- output folders ----

constexpr const char* kManifestTitle = "radvio output folder (docs/run-folders.md)";
constexpr const char* kStateWriting = "state: writing";
constexpr const char* kStateComplete = "state: complete";

struct Manifest {
  bool ours = false, complete = false;
  std::set<std::string> files, dirs;  // relative to the folder
};

// A manifest entry may name only a path inside the folder.
bool insidePath(const std::string& rel) {
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute() || p.lexically_normal().string() != rel) return false;
  return std::none_of(p.begin(), p.end(), [](const fs::path& c) { return c == ".."; });
}

Manifest readManifest(const fs::path& dir) {
  Manifest m;
  std::ifstream in(dir / kManifestFile);
  std::string line;
  if (!in || !std::getline(in, line) || line != kManifestTitle) return m;
  std::string last;
  while (std::getline(in, line)) {
    if (line.rfind("file ", 0) == 0 && insidePath(line.substr(5))) {
      m.files.insert(line.substr(5));
    } else if (line.rfind("dir ", 0) == 0 && insidePath(line.substr(4))) {
      m.dirs.insert(line.substr(4));
    } else if (line != kStateWriting && line != kStateComplete) {
      return m;  // not a manifest we wrote
    }
    last = line;
  }
  m.ours = true;
  m.complete = last == kStateComplete;
  return m;
}

// Every entry under `dir` but the manifest, relative, directories flagged; sorted.
std::vector<std::pair<std::string, bool>> entriesOf(const fs::path& dir) {
  std::vector<std::pair<std::string, bool>> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const std::string rel = fs::relative(it->path(), dir).string();
    if (rel == kManifestFile || rel == std::string(kManifestFile) + ".tmp") continue;
    out.emplace_back(rel, it->is_directory() && !it->is_symlink());
  }
  if (ec) throw OutputFolderError(dir.string() + ": cannot be listed: " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

void writeManifest(const fs::path& dir, const std::vector<std::pair<std::string, bool>>& entries,
                   const char* state) {
  const fs::path tmp = dir / (std::string(kManifestFile) + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << kManifestTitle << "\n";
    for (const auto& [rel, is_dir] : entries) out << (is_dir ? "dir " : "file ") << rel << "\n";
    out << state << "\n";
    out.flush();
    if (!out) throw OutputFolderError((dir / kManifestFile).string() + ": cannot be written");
  }
  std::error_code ec;
  fs::rename(tmp, dir / kManifestFile, ec);
  if (ec) throw OutputFolderError((dir / kManifestFile).string() + ": cannot be written: " +
                                  ec.message());
}

std::string examples(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < 3; ++i) out += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > 3) out += " and " + std::to_string(names.size() - 3) + " more";
  return out;
}

// Entries of `dir` no complete manifest lists.
std::vector<std::string> unlisted(const fs::path& dir, const Manifest& m) {
  std::vector<std::string> out;
  for (const auto& [rel, is_dir] : entriesOf(dir)) {
    if (!(is_dir ? m.dirs : m.files).count(rel)) out.push_back(rel);
  }
  return out;
}

}  // namespace

std::string folderNameProblem(const std::string& name) {
  if (name.empty()) return "must not be empty (1.." + std::to_string(kMaxFolderNameLength) +
                           " letters, digits, '_', '-' or '.')";
  if (name.size() > kMaxFolderNameLength) {
    return "is " + std::to_string(name.size()) + " characters long; a folder name has 1.." +
           std::to_string(kMaxFolderNameLength);
  }
  const bool allowed = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-' || c == '.';
  });
  if (!allowed || name.front() == '.') {
    return "must be a folder name of letters, digits, '_', '-' or '.' (not first; no path), got '" +
           name + "'";
  }
  return "";
}

FolderState folderState(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return FolderState::kEmpty;
  if (!fs::is_directory(dir, ec)) return FolderState::kForeign;
  if (fs::is_empty(dir, ec)) return FolderState::kEmpty;
  const Manifest m = readManifest(dir);
  if (!m.ours) return FolderState::kForeign;
  if (!m.complete) return FolderState::kIncomplete;
  return unlisted(dir, m).empty() ? FolderState::kComplete : FolderState::kForeign;
}

OutputFolder OutputFolder::inside(const std::string& parent, const std::string& name, bool force,
                                  const std::string& what) {
  const std::string problem = folderNameProblem(name);
  if (!problem.empty()) throw OutputFolderError("the " + what + " name " + problem);
  std::error_code ec;
  fs::path base = fs::weakly_canonical(fs::absolute(parent), ec);
  if (base.has_relative_path() && base.filename().empty()) base = base.parent_path();  // "runs/"
  const fs::path dir = fs::weakly_canonical(fs::absolute(fs::path(parent) / name), ec);
  if (ec || dir.parent_path() != base) {
    throw OutputFolderError((fs::path(parent) / name).string() + ": the " + what +
                            " resolves to " + dir.string() + ", outside " + parent +
                            " (a symbolic link?): refused");
  }
  return OutputFolder((fs::path(parent) / name).string(), force, what);
}

OutputFolder OutputFolder::at(const std::string& dir, bool force, const std::string& what) {
  return OutputFolder(dir, force, what);
}

OutputFolder::OutputFolder(std::string path, bool force, const std::string& what)
    : path_(std::move(path)) {
  const fs::path dir(path_);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputFolderError(path_ + ": the " + what + " is a file, not a folder: refused");
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputFolderError(path_ + ": cannot create the " + what + ": " + ec.message());
  lock_fd_ = ::open(path_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0) throw OutputFolderError(path_ + ": cannot open the " + what);
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputFolderError(path_ + ": another radvio process is writing this " + what +
                            " now: refused");
  }
  try {
    const Manifest m = readManifest(dir);
    if (fs::is_empty(dir, ec)) {
      replaced_ = FolderState::kEmpty;
    } else if (!m.ours) {
      std::vector<std::string> names;
      for (const auto& e : entriesOf(dir)) names.push_back(e.first);
      throw OutputFolderError(path_ + ": the " + what + " already holds files no radvio run "
                              "listed as its own (" + examples(names) + "): refused, even with "
                              "--force; choose another folder, or move them away");
    } else if (!m.complete) {
      // a run of ours that did not finish; it claimed the folder empty, so all in it is its own
      replaced_ = FolderState::kIncomplete;
      const auto entries = entriesOf(dir);  // sorted: a folder's entries after it
      for (auto it = entries.rbegin(); it != entries.rend(); ++it) fs::remove(dir / it->first, ec);
    } else {
      const std::vector<std::string> others = unlisted(dir, m);
      if (!others.empty()) {
        throw OutputFolderError(path_ + ": the " + what + " holds an earlier run and " +
                                std::to_string(others.size()) + " entries it did not write (" +
                                examples(others) + "): nothing removed; move them away");
      }
      if (!force) {
        throw OutputFolderError(path_ + ": the " + what + " holds an earlier complete run (" +
                                std::to_string(m.files.size()) + " files, listed in its " +
                                kManifestFile + "): refused; --force replaces it, removing only "
                                "those files");
      }
      replaced_ = FolderState::kComplete;
      for (const std::string& f : m.files) fs::remove(dir / f, ec);
      for (auto it = m.dirs.rbegin(); it != m.dirs.rend(); ++it) fs::remove(dir / *it, ec);
    }
    if (!entriesOf(dir).empty()) {
      throw OutputFolderError(path_ + ": the earlier run's files could not all be removed");
    }
    writeManifest(dir, {}, kStateWriting);
  } catch (...) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

OutputFolder::OutputFolder(OutputFolder&& other) noexcept
    : path_(std::move(other.path_)), lock_fd_(other.lock_fd_), replaced_(other.replaced_) {
  other.lock_fd_ = -1;
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void OutputFolder::complete() { writeManifest(path_, entriesOf(path_), kStateComplete); }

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
  options.association.overlap_only = options.association.overlap_only || run.overlap_only;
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
