// radvio: the one command-line program of the project, a CLI11 app with a subcommand per entry
// of the command table; `radvio --help` lists them all. Two executables share this main: `radvio`
// (no simulator: it links neither MuJoCo nor OSMesa) and `radvio-sim` (the commands that fly the
// simulator). Each parses the commands it holds and hands the others, arguments unchanged, to its
// sibling in the same folder before parsing (execv: the exit code, the output and the signals are
// the sibling's own), since only the sibling knows their options.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>

#include "command.h"
#include "rvio/config/yaml_config.h"
#include "rvio/process/process.h"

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
    {"campaign", "fly a campaign file (scenarios x values x seeds), resumable, then merge",
     Program::kSimulator},
    {"record", "fly a scenario and write it as a dataset folder", Program::kSimulator},
    {"sim", "fly a scenario headless: ground truth, IMU and radar", Program::kSimulator},
    {"ros-bridge", "fly a scenario live on ROS 1 and score an external odometry node",
     Program::kSimulator},
    {"replay", "run the estimator on a dataset folder", Program::kRadvio},
    {"eval", "score an estimate against ground truth (TUM files)", Program::kRadvio},
    {"table", "results table (results.md, results.csv) from runs", Program::kRadvio},
    {"plot", "figures of a run (PNG, matplotlib)", Program::kRadvio},
    {"version", "print versions", Program::kSimulator},
};

const char* programFile(Program p) { return p == Program::kRadvio ? "radvio" : "radvio-sim"; }

std::vector<std::string>& arguments() {
  static std::vector<std::string> args;
  return args;
}

std::map<std::string, CommandDefine>& registry() {
  static std::map<std::string, CommandDefine> cmds;
  return cmds;
}

const CommandInfo* findCommand(const std::string& name) {
  for (const auto& c : kCommands) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

/// Replaces this process by the sibling program holding `info`; returns only on failure.
int runInSibling(const CommandInfo& info, int argc, char** argv) {
  const std::filesystem::path sibling =
      std::filesystem::path(process::selfExecutable(argv[0])).parent_path() /
      programFile(info.program);
  std::vector<char*> args(argv, argv + argc);
  args.push_back(nullptr);
  ::execv(sibling.c_str(), args.data());
  std::cerr << "radvio " << info.name << ": error: this command is in " << sibling.string()
            << ", which could not be started (" << std::strerror(errno) << "); radvio-sim is "
            << "built beside radvio when MuJoCo and OSMesa are installed (tools/setup)\n";
  return 1;
}

// CLI11 names a missing option without its value ("--out is required"): add the value's name.
std::string usageMessage(const CLI::App& cmd, const CLI::ParseError& e) {
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    for (const CLI::Option* o : cmd.get_options()) {
      if (o->get_required() && o->count() == 0 && !o->get_lnames().empty()) {
        return o->get_name() + " " + o->get_type_name() + " is required";
      }
    }
  }
  return e.what();
}

// One line naming what is wrong, one pointing at the help; exit code 2.
int usageError(const CLI::App& cmd, const std::string& message) {
  const std::string name = cmd.get_parent() ? "radvio " + cmd.get_name() : "radvio";
  std::cerr << name << ": " << message << "\nsee '" << name << " --help'\n";
  return 2;
}

}  // namespace

std::string commandLine() {
  std::string line = "radvio";
  for (const std::string& a : arguments()) line += " " + a;
  return line;
}

CommandRegistration::CommandRegistration(std::string name, CommandDefine define) {
  if (!findCommand(name)) {
    std::cerr << "radvio: internal error: command '" << name << "' is not in the command table\n";
    std::abort();
  }
  registry()[name] = define;
}

}  // namespace rvio::tools

int main(int argc, char** argv) {
  using namespace rvio::tools;
  arguments().assign(argv + 1, argv + argc);
  const std::string first = argc > 1 ? argv[1] : "";
  const CommandInfo* info = findCommand(first);
  if (info && !registry().count(first)) return runInSibling(*info, argc, argv);

  CLI::App app("Radar-visual-inertial odometry test bench.", "radvio");
  app.get_formatter()->label("SUBCOMMAND", "COMMAND");  // shared with the commands' help
  std::map<std::string, CommandRun> runs;
  for (const CommandInfo& c : kCommands) {
    CLI::App* cmd = app.add_subcommand(c.name, c.summary)->group("Commands");
    const auto define = registry().find(c.name);
    if (define != registry().end()) runs[c.name] = define->second(*cmd);
  }
  app.require_subcommand(1);
  app.footer("radvio <command> --help documents each command.");
  if (first.empty() || first == "help" || first == "-h" || first == "--help") {
    (first.empty() ? std::cerr : std::cout) << app.help();
    return first.empty() ? 2 : 0;
  }
  if (!info) {
    return usageError(app, first[0] == '-' ? "options follow the command: radvio <command> " + first
                                           : "unknown command '" + first + "'");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();  // the chosen command's
    return 0;
  } catch (const CLI::ParseError& e) {
    const CLI::App& cmd = *app.get_subcommand(first);
    return usageError(cmd, usageMessage(cmd, e));
  }
  const CLI::App& cmd = *app.get_subcommand(first);
  try {
    return runs.at(first)();
  } catch (const UsageError& e) {
    return usageError(cmd, e.what());
  } catch (const rvio::config::ConfigError& e) {
    std::cerr << e.what() << "\n";  // it names the file, line and key already
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "radvio " << first << ": " << e.what() << "\n";
    return 1;
  }
}
