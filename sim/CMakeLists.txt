# The simulation-in-the-loop harness, one library per folder (sim/src/<name>, headers in
# sim/include/rvio/sim/<name>):
#   stream    messages in time order, datasets (EuRoC/ASL layout), PNG codec, fault injection:
#             no MuJoCo, no OSMesa, no estimator internals (a dataset tool links only this)
#   pipeline  the four configurations on one stream, run folders, metrics: no MuJoCo, no OSMesa
#             (radvio replay is stream + pipeline)
#   world     MuJoCo world, quadrotor, trajectories, controller, truth, IMU and radar sensors
#   render    the OSMesa renderer and the camera chain on it
#   harness   scenarios, live runs, sweeps, expected outcomes, child runs
rvio_library(stream SOURCES src/stream INCLUDE include
  PUBLIC_DEPS core config sensors estimator
  PRIVATE_DEPS PkgConfig::LIBDEFLATE Threads::Threads opencv_imgcodecs)
rvio_library(pipeline SOURCES src/pipeline INCLUDE include
  PUBLIC_DEPS stream estimator eval
  PRIVATE_DEPS Threads::Threads opencv_imgcodecs)
rvio_library(world SOURCES src/world INCLUDE include
  PUBLIC_DEPS core sensors scenes mujoco::mujoco)
rvio_library(render SOURCES src/render INCLUDE include
  PUBLIC_DEPS world sensors
  PRIVATE_DEPS mujoco::mujoco PkgConfig::OSMESA opencv_imgcodecs)
rvio_library(harness SOURCES src/harness INCLUDE include
  PUBLIC_DEPS pipeline stream world render scenes sensors eval config
  PRIVATE_DEPS process Threads::Threads)
