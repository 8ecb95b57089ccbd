# The `radvio` program. Its commands live one per file, cmd_<name>.cpp, and register themselves
# (radvio/command.h).
#   radvio      replay, eval, table, plot, version: datasets and run folders, no simulator (links
#               neither MuJoCo nor OSMesa, so it runs on a robot's computer or a cluster node)
#   radvio-sim  run, record, sim, suite, sweep: the simulator's commands; `radvio run ...` hands
#               its arguments to the radvio-sim beside it, so users type one program name
# Command lines are parsed by CLI11 (Debian libcli11-dev, header-only): a subcommand per command,
# its options with their checks declared in its cmd_<name>.cpp.
find_package(CLI11 2.1 CONFIG REQUIRED)
add_library(radvio_cli STATIC radvio/main.cpp radvio/option_checks.cpp radvio/run_common.cpp)
target_include_directories(radvio_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/radvio)
target_link_libraries(radvio_cli PUBLIC CLI11::CLI11 pipeline stream eval process)
rvio_target_defaults(radvio_cli)
# CLI11 is header-only and heavy (about 3 s of every file that includes it): parsed once per target.
target_precompile_headers(radvio_cli PRIVATE <CLI/CLI.hpp>)
target_compile_definitions(radvio_cli PRIVATE RVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB radvio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/radvio/cmd_*.cpp)
add_executable(radvio ${radvio_sources})
target_link_libraries(radvio PRIVATE radvio_cli)
rvio_target_defaults(radvio)
target_precompile_headers(radvio PRIVATE <CLI/CLI.hpp>)
target_compile_definitions(radvio PRIVATE RVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB radvio_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/radvio/sim/cmd_*.cpp)
add_executable(radvio-sim ${radvio_sim_sources})
target_link_libraries(radvio-sim PRIVATE radvio_cli harness)
rvio_target_defaults(radvio-sim)
target_precompile_headers(radvio-sim PRIVATE <CLI/CLI.hpp>)
target_compile_definitions(radvio-sim PRIVATE RVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              RVIO_SIMULATOR_PROGRAM=1)
add_dependencies(radvio radvio-sim)

# ROS 1 bags (docs/ros.md): replay BAG.bag in radvio, record --format rosbag in radvio-sim; without
# ROS both say so when asked for a bag.
target_sources(radvio-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/radvio/sim/record_rosbag.cpp)
if(RVIO_ROS)
  foreach(program radvio radvio-sim)
    target_link_libraries(${program} PRIVATE ros)
    target_compile_definitions(${program} PRIVATE RVIO_WITH_ROS=1)
  endforeach()
  target_link_libraries(radvio-sim PRIVATE ROS1::node)  # ros-bridge
  # radvio_node: the built-in estimator as a ROS 1 node (no simulator)
  add_executable(radvio_node radvio/ros_node.cpp)
  target_link_libraries(radvio_node PRIVATE ros pipeline ROS1::node CLI11::CLI11)
  rvio_target_defaults(radvio_node)
  add_dependencies(radvio radvio_node)
endif()

if(RVIO_BUILD_BENCHMARKS)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE harness)
    rvio_target_defaults(${name})
    target_compile_definitions(${name} PRIVATE RVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
