// radvio: the one command-line program of the project. `radvio --help` lists the subcommands.
// Two executables share this main: `radvio` (no simulator: it links neither MuJoCo nor OSMesa)
// and `radvio-sim` (the commands that fly the simulator). Each runs the commands it holds and
// hands the others, arguments unchanged, to its sibling in the same folder (execv: the exit code,
// the output and the signals are the sibling's own).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>

#include "command.h"

namespace rvio::tools {
namespace {

enum class Program { kRadvio, kSimulator };

struct CommandInfo {
  const char* name;
  const char* summary;
  Program program;
};

// Every command, in the order `radvio --help` lists them.
constexpr CommandInfo kCommands[] = {
    {"run", "fly a scenario and score every estimator configuration", Program::kSimulator},
    {"suite", "fly many scenarios in parallel, then the results table", Program::kSimulator},
    {"sweep", "fly a scenario at every value of one parameter, then a table and a plot",
     Program::kSimulator},
    {"record", "fly a scenario and write it as a dataset folder", Program::kSimulator},
    {"sim", "fly a scenario headless: ground truth, IMU and radar", Program::kSimulator},
    {"replay", "run the estimator on a dataset folder", Program::kRadvio},
    {"eval", "score an estimate against ground truth (TUM files)", Program::kRadvio},
    {"table", "results table (results.md, results.csv) from runs", Program::kRadvio},
    {"plot", "figures of a run (PNG, matplotlib)", Program::kRadvio},
    {"version", "print versions", Program::kSimulator},
};

const char* programFile(Program p) { return p == Program::kRadvio ? "radvio" : "radvio-sim"; }

std::map<std::string, CommandFn>& registry() {
  static std::map<std::string, CommandFn> cmds;
  return cmds;
}

const CommandInfo* findCommand(const std::string& name) {
  for (const auto& c : kCommands) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

void printUsage(std::ostream& out) {
  out << "usage: radvio <command> [options]   (radvio <command> --help for details)\n\n"
      << "Radar-visual-inertial odometry test bench.\n\ncommands:\n";
  for (const auto& c : kCommands) {
    const size_t pad = 10 - std::min<size_t>(9, std::strlen(c.name));
    out << "  " << c.name << std::string(pad, ' ') << c.summary << "\n";
  }
}

/// Replaces this process by the sibling program holding `info`; returns only on failure.
int runInSibling(const CommandInfo& info, int argc, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path sibling =
      (ec ? std::filesystem::path(argv[0]).parent_path() : self.parent_path()) /
      programFile(info.program);
  std::vector<char*> args(argv, argv + argc);
  args.push_back(nullptr);
  ::execv(sibling.c_str(), args.data());
  std::cerr << "radvio " << info.name << ": error: this command is in " << sibling.string()
            << ", which could not be started (" << std::strerror(errno) << "); radvio-sim is "
            << "built beside radvio when MuJoCo and OSMesa are installed (tools/setup)\n";
  return 1;
}

}  // namespace

CommandRegistration::CommandRegistration(std::string name, CommandFn run) {
  if (!findCommand(name)) {
    std::cerr << "radvio: internal error: command '" << name << "' is not in the command table\n";
    std::abort();
  }
  registry()[name] = run;
}

}  // namespace rvio::tools

int main(int argc, char** argv) {
  using namespace rvio::tools;
  if (argc < 2) {
    printUsage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(std::cout);
    return 0;
  }
  const CommandInfo* info = findCommand(name);
  if (!info) {
    std::cerr << "radvio: unknown command '" << name << "'\n\n";
    printUsage(std::cerr);
    return 2;
  }
  const auto local = registry().find(name);
  if (local == registry().end()) return runInSibling(*info, argc, argv);
  try {
    return local->second(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "radvio " << name << ": error: " << e.what() << "\n";
    return 1;
  }
}
