// Child processes, the one way the project starts a program: posix_spawnp with the arguments as
// they are (no shell ever reads a path, a name or a value), stdin from /dev/null, stdout and
// stderr together to the parent's, to a pipe the handle reads, or to a log file.
//
//   Child c = spawn({"radvio-sim", "run", file}, {Output::toFile("logs/a.log")});
//   while (!c.poll()) sleep(...);          // or c.wait()
//   ProcessResult r = runProcess({"git", "describe"});   // waits, output captured
#pragma once

#include <sys/types.h>

#include <csignal>
#include <optional>
#include <string>
#include <vector>

namespace rvio::process {

/// Where a child's stdout and stderr go (both to the same place, interleaved as written).
struct Output {
  enum class Kind { kInherit, kCapture, kFile };
  Kind kind = Kind::kInherit;
  std::string file;  ///< kFile: created or truncated (mode 0644), relative to the parent's folder

  static Output inherit() { return {}; }
  static Output capture() { return {Kind::kCapture, {}}; }
  static Output toFile(std::string path) { return {Kind::kFile, std::move(path)}; }
};

struct SpawnOptions {
  Output output;
  std::string working_dir;  ///< the child's folder (must exist); empty: the parent's
};

/// A started child. Destroying a handle whose child still runs kills it (SIGKILL) and reaps it,
/// so an exception in the parent leaves no orphan or zombie behind.
class Child {
 public:
  Child(Child&& other) noexcept;
  Child& operator=(Child&& other) noexcept;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child();

  pid_t pid() const { return pid_; }
  /// The exit code once the child has ended (128 + N if signal N ended it), without blocking;
  /// nullopt while it runs. Reads what a captured child wrote so far, so it never blocks on a
  /// full pipe.
  std::optional<int> poll();
  /// Blocks until the child ends (and, when captured, closes its output); its exit code.
  int wait();
  /// Sends `signal` (default SIGTERM) unless the child has already been reaped.
  void kill(int signal = SIGTERM);
  /// What a captured child wrote so far; all of it once poll() or wait() returned a code.
  const std::string& output() const { return output_; }

 private:
  friend Child spawn(const std::vector<std::string>& argv, const SpawnOptions& options);
  Child(pid_t pid, int output_fd) : pid_(pid), output_fd_(output_fd) {}
  void readOutput(bool until_end);
  void reap(int status);

  pid_t pid_ = -1;
  int output_fd_ = -1;  ///< read end of the capture pipe; -1 if not captured or closed
  std::optional<int> exit_code_;
  std::string output_;
};

/// Starts argv[0] (searched on PATH unless it holds a '/') with argv. Throws std::runtime_error
/// naming the program (or the log file) if it cannot be started, std::invalid_argument for an
/// empty argv.
Child spawn(const std::vector<std::string>& argv, const SpawnOptions& options = {});

struct ProcessResult {
  int exit_code = -1;  ///< the program's exit status; 128 + N if killed by signal N
  std::string output;  ///< stdout and stderr, interleaved
};

/// spawn() with the output captured, then wait(). Throws as spawn() does.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& working_dir = "");

/// The running program's own file (/proc/self/exe); `fallback` if it cannot be read.
std::string selfExecutable(const std::string& fallback);

}  // namespace rvio::process
