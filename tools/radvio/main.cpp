// radvio: the one command-line program of the project. `radvio --help` lists the subcommands.
#include <algorithm>
#include <exception>
#include <iostream>

#include "command.h"

namespace rvio::tools {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> cmds;
  return cmds;
}

void printUsage(std::ostream& out) {
  out << "usage: radvio <command> [options]   (radvio <command> --help for details)\n\n"
      << "Radar-visual-inertial odometry test bench.\n\ncommands:\n";
  std::vector<Command> sorted = registry();
  std::sort(sorted.begin(), sorted.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  for (const auto& c : sorted) out << "  " << c.name << std::string(10 - std::min<size_t>(9, c.name.size()), ' ') << c.summary << "\n";
}
}  // namespace

CommandRegistration::CommandRegistration(std::string name, std::string summary, CommandFn run) {
  registry().push_back(Command{std::move(name), std::move(summary), run});
}

const std::vector<Command>& commands() { return registry(); }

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
  for (const auto& c : commands()) {
    if (c.name == name) {
      try {
        return c.run(std::vector<std::string>(argv + 2, argv + argc));
      } catch (const std::exception& e) {
        std::cerr << "radvio " << name << ": error: " << e.what() << "\n";
        return 1;
      }
    }
  }
  std::cerr << "radvio: unknown command '" << name << "'\n\n";
  printUsage(std::cerr);
  return 2;
}
