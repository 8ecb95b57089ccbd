// radvio version: versions of the program and of the libraries it runs on.
#include <iostream>

#include "command.h"
#include "rvio/sim/world/mujoco_runtime.h"

namespace rvio::tools {
namespace {

CommandRun defineVersion(CLI::App& cmd) {
  cmd.footer("Print the versions of radvio and of MuJoCo.");
  return [] {
    std::cout << "radvio 0.1.0\nMuJoCo " << sim::mujocoVersion() << "\n";
    return 0;
  };
}

const CommandRegistration reg{"version", &defineVersion};

}  // namespace
}  // namespace rvio::tools
