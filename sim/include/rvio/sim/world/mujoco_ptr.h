// Owning handles for MuJoCo's C objects: mjModel, mjData and the (2 MB, heap-only) mjVFS.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace rvio::sim {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// A fresh mjData for `model` (throws MujocoError through the installed handler on failure).
inline MjDataPtr makeData(const mjModel* model) { return MjDataPtr(mj_makeData(model)); }

}  // namespace rvio::sim
