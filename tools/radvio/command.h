// Subcommands of the `radvio` program. Each lives in its own cmd_<name>.cpp and registers itself:
//
//   static const rvio::tools::CommandRegistration reg{"sim", "fly a scenario headless", &runSim};
//
// A command gets its arguments after the subcommand name and returns the process exit code.
// Usage errors print the command's help and return 2; input errors print a message and return 1.
#pragma once

#include <string>
#include <vector>

namespace rvio::tools {

using CommandFn = int (*)(const std::vector<std::string>& args);

struct Command {
  std::string name;
  std::string summary;
  CommandFn run;
};

/// Registers a command at static-initialisation time.
struct CommandRegistration {
  CommandRegistration(std::string name, std::string summary, CommandFn run);
};

const std::vector<Command>& commands();

}  // namespace rvio::tools
