# The simulated world: MuJoCo model and quadrotor, trajectories, controller, OSMesa renderer,
# MuJoCo ray caster, the lockstep clock. Implements the sensors' world-query interfaces.
rvio_library(sim
  PUBLIC_DEPS estimator sensors scenes eval
  PRIVATE_DEPS mujoco::mujoco PkgConfig::OSMESA PkgConfig::LIBDEFLATE Threads::Threads
               opencv_imgcodecs)
