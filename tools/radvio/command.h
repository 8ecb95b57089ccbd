// Subcommands of the `radvio` program. Each lives in its own cmd_<name>.cpp and registers itself:
//
//   static const rvio::tools::CommandRegistration reg{"sim", &runSim};
//
// Its summary and the program that holds it (radvio, or radvio-sim for the commands that need the
// simulator) are in the one command table, main.cpp. A command gets its arguments after the
// subcommand name and returns the process exit code. Usage errors print the command's help and
// return 2; input errors print a message and return 1.
#pragma once

#include <string>
#include <vector>

namespace rvio::tools {

using CommandFn = int (*)(const std::vector<std::string>& args);

/// Registers a command at static-initialisation time (its name must be in the command table).
struct CommandRegistration {
  CommandRegistration(std::string name, CommandFn run);
};

}  // namespace rvio::tools
