// radvio version: versions of the program and of the libraries it runs on.
#include <iostream>

#include "args.h"
#include "command.h"
#include "rvio/sim/world/mujoco_runtime.h"

namespace rvio::tools {
namespace {

int runVersion(const std::vector<std::string>& args) {
  ArgParser p("radvio version", "Print the versions of radvio and of MuJoCo.");
  try {
    if (!p.parse(args)) return 0;
  } catch (const UsageError& e) {
    std::cerr << "radvio version: " << e.what() << "\n\n" << p.help();
    return 2;
  }
  std::cout << "radvio 0.1.0\nMuJoCo " << sim::mujocoVersion() << "\n";
  return 0;
}

const CommandRegistration reg{"version", &runVersion};

}  // namespace
}  // namespace rvio::tools
