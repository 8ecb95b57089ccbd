// Process-wide MuJoCo setup: error handlers that throw instead of exiting the process.
#pragma once

#include <stdexcept>
#include <string>

namespace rvio::sim {

/// Thrown when MuJoCo reports an error (mju_error would otherwise exit the process).
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs throwing error / logging warning handlers once; safe to call many times.
void installMujocoHandlers();

/// MuJoCo's version string, e.g. "2.2.2".
std::string mujocoVersion();

}  // namespace rvio::sim
