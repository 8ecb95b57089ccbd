// Subcommands of the `radvio` program. Each lives in its own cmd_<name>.cpp: it declares its
// options on the CLI11 subcommand main.cpp made for it and returns what runs the command once
// the command line has been parsed, then registers itself:
//
//   CommandRun defineSim(CLI::App& cmd);   // cmd.add_option(...), return [args] { ... };
//   const rvio::tools::CommandRegistration reg{"sim", &defineSim};
//
// Its summary and the program that holds it (radvio, or radvio-sim for the commands that need the
// simulator) are in the one command table, main.cpp. Exit codes: a usage error (CLI11's, or a
// UsageError a command throws) prints one line naming the option and what is allowed and returns
// 2; an input error (any other exception) prints its message and returns 1.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>

namespace rvio::tools {

/// A bad command line found after parsing (e.g. two options that do not go together): exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs a parsed command; returns the process exit code.
using CommandRun = std::function<int()>;
/// Declares a command's options on `cmd` (bound to values the returned CommandRun reads).
using CommandDefine = CommandRun (*)(CLI::App& cmd);

/// The command line as typed, "radvio <command> <arguments...>" (for a run's record of itself).
std::string commandLine();

/// Registers a command at static-initialisation time (its name must be in the command table).
struct CommandRegistration {
  CommandRegistration(std::string name, CommandDefine define);
};

}  // namespace rvio::tools
