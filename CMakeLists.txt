cmake_minimum_required(VERSION 3.25)
project(radvio VERSION 0.1.0 LANGUAGES C CXX)

# A library per purpose, one dependency direction (docs/architecture.md):
#   base (core, config, process)  <-  estimator, eval, scenes, sensors
#   <-  sim: stream <- pipeline;  world <- render;  harness (all of sim)  <-  tools
# `cmake --build --preset release --target architecture` (and the ctest architecture.check) fails
# on any include or link against that direction.

option(RVIO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RVIO_BUILD_TOOLS "Build the radvio program" ON)
option(RVIO_BUILD_BENCHMARKS "Build the benchmark programs" ON)
# ROS 1 bags in and out, radvio_node (docs/ros.md): AUTO builds them when the ROS 1 packages are
# installed (tools/setup), ON requires them, OFF leaves them out.
set(RVIO_WITH_ROS AUTO CACHE STRING "Build the ROS 1 parts: AUTO, ON or OFF")
set_property(CACHE RVIO_WITH_ROS PROPERTY STRINGS AUTO ON OFF)
option(RVIO_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; the fuzz preset)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/RvioOptions.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # metrics.json, manifest.json (rvio/eval/json_io.h)
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # fast PNG inflate on replay
find_package(Threads REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
if(RVIO_WITH_ROS STREQUAL "ON")
  find_package(ROS1 REQUIRED)
elseif(RVIO_WITH_ROS STREQUAL "AUTO")
  find_package(ROS1)
endif()
set(RVIO_ROS OFF)  # the ROS parts are built
if(ROS1_FOUND)
  set(RVIO_ROS ON)
endif()
message(STATUS "ROS 1 parts (RVIO_WITH_ROS=${RVIO_WITH_ROS}): ${RVIO_ROS}")

add_subdirectory(base)
add_subdirectory(estimator)
add_subdirectory(eval)
add_subdirectory(sensors)
add_subdirectory(scenes)
add_subdirectory(sim)
if(RVIO_ROS)
  add_subdirectory(ros)
endif()
if(RVIO_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(RVIO_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(RVIO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(test)
endif()
