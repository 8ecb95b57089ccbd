#include "rvio/process/process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace rvio::process {
namespace {

std::string errnoText(int err) { return std::strerror(err); }

// The file actions of one spawn; destroyed on every path out.
struct FileActions {
  posix_spawn_file_actions_t actions;
  FileActions() { posix_spawn_file_actions_init(&actions); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions); }
};

// A descriptor of the parent's, closed on every path out of spawn().
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

Child spawn(const std::vector<std::string>& argv, const SpawnOptions& options) {
  if (argv.empty()) throw std::invalid_argument("spawn: empty argv");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  FileActions fa;
  posix_spawn_file_actions_addopen(&fa.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  // the parent's descriptors are close-on-exec; dup2 gives the child its own copies
  Fd read_end, write_end;
  if (options.output.kind == Output::Kind::kCapture) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + errnoText(errno));
    read_end.fd = fds[0];
    write_end.fd = fds[1];
  } else if (options.output.kind == Output::Kind::kFile) {
    write_end.fd = ::open(options.output.file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC,
                          0644);
    if (write_end.fd < 0) {
      throw std::runtime_error("cannot start " + argv[0] + ": its log file " +
                               options.output.file + " cannot be written (" + errnoText(errno) +
                               ")");
    }
  }
  if (write_end.fd >= 0) {
    posix_spawn_file_actions_adddup2(&fa.actions, write_end.fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&fa.actions, write_end.fd, STDERR_FILENO);
  }
  if (!options.working_dir.empty()) {
    // checked here: a failed chdir in the child would read as a missing program
    struct stat st {};
    if (::stat(options.working_dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
      throw std::runtime_error("cannot start " + argv[0] + ": no such working folder " +
                               options.working_dir);
    }
    posix_spawn_file_actions_addchdir_np(&fa.actions, options.working_dir.c_str());
  }

  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, args[0], &fa.actions, nullptr, args.data(), environ);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + errnoText(rc));
  const int output_fd = read_end.fd;
  read_end.fd = -1;  // the handle owns it now
  return Child(pid, output_fd);
}

Child::Child(Child&& other) noexcept
    : pid_(other.pid_),
      output_fd_(other.output_fd_),
      exit_code_(other.exit_code_),
      output_(std::move(other.output_)) {
  other.pid_ = -1;
  other.output_fd_ = -1;
}

Child& Child::operator=(Child&& other) noexcept {
  if (this != &other) {
    Child gone(std::move(*this));  // ends our current child, if any
    pid_ = other.pid_;
    output_fd_ = other.output_fd_;
    exit_code_ = other.exit_code_;
    output_ = std::move(other.output_);
    other.pid_ = -1;
    other.output_fd_ = -1;
  }
  return *this;
}

Child::~Child() {
  if (output_fd_ >= 0) ::close(output_fd_);
  if (pid_ > 0 && !exit_code_) {
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
}

void Child::readOutput(bool until_end) {
  char buf[4096];
  while (output_fd_ >= 0) {
    pollfd p{output_fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, until_end ? -1 : 0);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return;  // nothing to read yet
    const ssize_t n = ::read(output_fd_, buf, sizeof buf);
    if (n > 0) {
      output_.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      ::close(output_fd_);  // the child (and all it started) closed its end
      output_fd_ = -1;
    }
  }
}

void Child::reap(int status) {
  if (WIFEXITED(status)) {
    exit_code_ = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    exit_code_ = 128 + WTERMSIG(status);
  } else {
    exit_code_ = -1;
  }
}

std::optional<int> Child::poll() {
  if (exit_code_) return exit_code_;
  if (pid_ <= 0) throw std::logic_error("poll: no child");
  readOutput(false);
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == 0 || (r < 0 && errno == EINTR)) return std::nullopt;
  if (r < 0) throw std::runtime_error("waitpid: " + errnoText(errno));
  reap(status);
  readOutput(true);
  return exit_code_;
}

int Child::wait() {
  if (exit_code_) return *exit_code_;
  if (pid_ <= 0) throw std::logic_error("wait: no child");
  readOutput(true);  // first: a child blocked on a full pipe would never end
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid: " + errnoText(errno));
  }
  reap(status);
  return *exit_code_;
}

void Child::kill(int signal) {
  if (pid_ > 0 && !exit_code_) ::kill(pid_, signal);
}

ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& working_dir) {
  Child child = spawn(argv, {Output::capture(), working_dir});
  ProcessResult result;
  result.exit_code = child.wait();
  result.output = child.output();
  return result;
}

std::string selfExecutable(const std::string& fallback) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? fallback : p.string();
}

}  // namespace rvio::process
