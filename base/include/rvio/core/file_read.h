// Bounded reading of the files a user gives us: every parser of a user file reads through here.
//
// A file must be a regular file no larger than the limit of its kind. A directory, a device such
// as /dev/zero, a FIFO or a socket is refused before anything is read, so no parser reads without
// end or allocates what the file asks for. Each problem is one sentence naming the file:
//   "runs/x/metrics.json: is a directory, not a file"
//   "/dev/zero: is not a regular file (a device, FIFO or socket)"
//   "big.tum: is 1536.0 MiB, more than the 1024 MiB a TUM trajectory file may hold"
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace rvio {

/// A kind of input file and the most it may hold.
struct FileKind {
  const char* name;         ///< for messages: "a <name> file may hold"
  std::uint64_t max_bytes;  ///< larger files are refused
};

inline constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
/// Scenario, estimator and odometry settings, calibration YAMLs, dataset.yaml: a few kB each.
inline constexpr FileKind kSettingsFile{"YAML settings", 16 * kMiB};
/// metrics.json and manifests: a few kB each.
inline constexpr FileKind kJsonFile{"JSON", 64 * kMiB};
/// TUM trajectories: about 100 bytes per pose (1024 MiB: ten million poses).
inline constexpr FileKind kTrajectoryFile{"TUM trajectory", 1024 * kMiB};
/// A dataset's CSVs: about 100 bytes per row (1024 MiB: 1 kHz IMU samples for three hours).
inline constexpr FileKind kDatasetCsvFile{"dataset CSV", 1024 * kMiB};
/// One camera image (a 32768 x 32768 8-bit PNG stored uncompressed is 1 GiB; ours are < 1 MiB).
inline constexpr FileKind kImageFile{"image", 256 * kMiB};

/// What is wrong with `path` as an input of `kind`, without the path; "" when it is a readable
/// regular file within the limit.
inline std::string fileProblem(const std::string& path, const FileKind& kind) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return "does not exist";
    if (errno == EACCES) return "cannot be read (permission denied)";
    return std::string("cannot be read: ") + std::strerror(errno);
  }
  if (S_ISDIR(st.st_mode)) return "is a directory, not a file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file (a device, FIFO or socket)";
  if (static_cast<std::uint64_t>(st.st_size) > kind.max_bytes) {
    char size[32];
    std::snprintf(size, sizeof size, "%.1f", static_cast<double>(st.st_size) / kMiB);
    return "is " + std::string(size) + " MiB, more than the " +
           std::to_string(kind.max_bytes / kMiB) + " MiB a " + kind.name + " file may hold";
  }
  return "";
}

/// An input file that cannot be read: what() is "<path>: <problem>".
class FileReadError : public std::runtime_error {
 public:
  FileReadError(const std::string& path, const std::string& problem)
      : std::runtime_error(path + ": " + problem), problem_(problem) {}
  /// The problem without the path ("is a directory, not a file").
  const std::string& problem() const { return problem_; }

 private:
  std::string problem_;
};

/// The whole of `path` (bytes as stored). Throws FileReadError on every problem of fileProblem(),
/// and when the file grows past the limit while it is read.
inline std::string readFile(const std::string& path, const FileKind& kind) {
  const std::string problem = fileProblem(path, kind);
  if (!problem.empty()) throw FileReadError(path, problem);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw FileReadError(path, std::string("cannot be opened: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f.get())) > 0;) {
    if (text.size() + n > kind.max_bytes) {
      throw FileReadError(path,
                          "grew past the " + std::to_string(kind.max_bytes / kMiB) + " MiB a " +
                              kind.name + " file may hold while it was read");
    }
    text.append(buffer, n);
  }
  if (std::ferror(f.get())) {
    throw FileReadError(path, std::string("cannot be read: ") + std::strerror(errno));
  }
  return text;
}

}  // namespace rvio
