# The dependency direction, one block per library (docs/architecture.md draws it):
#   RVIO_FILES_<lib>     the folders holding its headers and sources
#   RVIO_INCLUDES_<lib>  the rvio/... include prefixes its files may use
#   RVIO_LINKS_<lib>     the libraries of ours it may link
#   RVIO_EXTERNAL_<lib>  forbidden external headers it may include all the same (a regex)
# Forbidden external headers unless named: MuJoCo, OpenGL/OSMesa, ROS.
set(RVIO_ROS_HEADERS "ros/|rosbag/|sensor_msgs/|nav_msgs/|geometry_msgs/|std_msgs/|tf2_msgs/|rosgraph_msgs/")
set(RVIO_FORBIDDEN_EXTERNAL "^(mujoco/|GL/|${RVIO_ROS_HEADERS})")
set(RVIO_RULES core config process estimator eval scenes sensors stream pipeline world render harness
    ros)

set(RVIO_FILES_core base/include/rvio/core)
set(RVIO_INCLUDES_core rvio/core/)

set(RVIO_FILES_config base/include/rvio/config base/src/config)
set(RVIO_INCLUDES_config rvio/core/ rvio/config/)
set(RVIO_LINKS_config core)

set(RVIO_FILES_process base/include/rvio/process base/src/process)
set(RVIO_INCLUDES_process rvio/process/)

set(RVIO_FILES_estimator estimator)
set(RVIO_INCLUDES_estimator rvio/core/ rvio/config/ rvio/estimator/)
set(RVIO_LINKS_estimator core config)

set(RVIO_FILES_eval eval)
set(RVIO_INCLUDES_eval rvio/core/ rvio/process/ rvio/eval/)
set(RVIO_LINKS_eval core process)

set(RVIO_FILES_scenes scenes)
set(RVIO_INCLUDES_scenes rvio/core/ rvio/scenes/)
set(RVIO_LINKS_scenes core)

set(RVIO_FILES_sensors sensors)
set(RVIO_INCLUDES_sensors rvio/core/ rvio/config/ rvio/sensors/)
set(RVIO_LINKS_sensors core config)

# A dataset carries the estimator settings of its recording (the radar prior, the overrides file).
set(RVIO_FILES_stream sim/include/rvio/sim/stream sim/src/stream)
set(RVIO_INCLUDES_stream rvio/core/ rvio/config/ rvio/sensors/ rvio/estimator/odometry_overrides.h
    rvio/sim/stream/)
set(RVIO_LINKS_stream core config sensors estimator)

set(RVIO_FILES_pipeline sim/include/rvio/sim/pipeline sim/src/pipeline)
set(RVIO_INCLUDES_pipeline rvio/core/ rvio/config/ rvio/estimator/ rvio/eval/ rvio/sim/stream/
    rvio/sim/pipeline/)
set(RVIO_LINKS_pipeline stream estimator eval)

set(RVIO_FILES_world sim/include/rvio/sim/world sim/src/world)
set(RVIO_INCLUDES_world rvio/core/ rvio/config/ rvio/sensors/ rvio/scenes/ rvio/sim/world/)
set(RVIO_LINKS_world core sensors scenes)
set(RVIO_EXTERNAL_world "^mujoco/")

set(RVIO_FILES_render sim/include/rvio/sim/render sim/src/render)
set(RVIO_INCLUDES_render rvio/core/ rvio/config/ rvio/sensors/ rvio/scenes/ rvio/sim/world/
    rvio/sim/render/)
set(RVIO_LINKS_render world sensors)
set(RVIO_EXTERNAL_render "^(mujoco/|GL/)")

set(RVIO_FILES_harness sim/include/rvio/sim/harness sim/src/harness)
set(RVIO_INCLUDES_harness rvio/core/ rvio/config/ rvio/process/ rvio/sensors/ rvio/scenes/
    rvio/estimator/ rvio/eval/ rvio/sim/)
set(RVIO_LINKS_harness pipeline stream world render scenes sensors eval config process)

# ROS 1 bags and nodes (built when ROS is found): the only library that includes ROS headers.
set(RVIO_FILES_ros ros)
set(RVIO_INCLUDES_ros rvio/core/ rvio/config/ rvio/eval/ rvio/sim/stream/ rvio/ros/)
set(RVIO_LINKS_ros core config stream eval)
set(RVIO_EXTERNAL_ros "^(${RVIO_ROS_HEADERS})")

# Test folders test/unit/<folder> follow the rules of these libraries.
set(RVIO_TESTS_base config process)
foreach(lib estimator eval sensors stream pipeline world render harness ros)
  set(RVIO_TESTS_${lib} ${lib})
endforeach()

# Link closures that may hold MuJoCo (mujoco::mujoco) and OSMesa (PkgConfig::OSMESA).
set(RVIO_MUJOCO_ALLOWED world render harness)
set(RVIO_OSMESA_ALLOWED render harness)
