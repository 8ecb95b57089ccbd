#include "rvio/sim/world/mujoco_runtime.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>

namespace rvio::sim {

namespace {
void throwingError(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }
void printingWarning(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }
}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = &throwingError;
    mju_user_warning = &printingWarning;
  });
}

std::string mujocoVersion() {
  const int v = mj_version();  // e.g. 222
  return std::to_string(v / 100) + "." + std::to_string((v / 10) % 10) + "." + std::to_string(v % 10);
}

}  // namespace rvio::sim
