# The bottom of the dependency graph: what every other library of ours shares.
#   core     header-only vocabulary: time (int64 ns), messages, conventions, seeded random streams
#   config   validated YAML reading (rvio::config): every key checked, every problem named
#   process  child processes: spawn, wait, capture (the one way the project starts a program)
add_library(core INTERFACE)
add_library(rvio::core ALIAS core)
target_include_directories(core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(core INTERFACE Eigen3::Eigen opencv_core)
target_include_directories(core SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_compile_features(core INTERFACE cxx_std_17)
set_property(GLOBAL APPEND PROPERTY RVIO_LIBRARIES core)

rvio_library(config SOURCES src/config PUBLIC_DEPS core yaml-cpp)
rvio_library(process SOURCES src/process)
