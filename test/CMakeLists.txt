# Tests: one GoogleTest program per folder. The folder gives the ctest label:
#   unit/<library>/  fast, no rendering of whole flights; each program links only <library>
#                    (and what it depends on), so an estimator test cannot reach MuJoCo  (CI)
#   unit/tools/      the radvio program's commands end to end on small inputs            (CI)
#   scenario/        short cut-down scenario runs                                        (CI)
#   slow/            full-length scenarios                    (on demand: ctest --preset all)
#   cluster/         campaigns on a real single-node Slurm (tools/cluster/slurm-local; root) (CI)
include(GoogleTest)

# Each label also gets a target building just its tests: `cmake --build ... --target unit_tests`
# (the sanitizer build of CI builds only what the unit label runs).
foreach(label unit scenario slow cluster)
  add_custom_target(${label}_tests)
endforeach()

# rvio_add_tests(FOLDER LABEL LIBS...): one test program for FOLDER/*_test.cpp, linking LIBS,
# named after the folder (unit/estimator -> test_estimator, scenario -> test_scenario). One
# program per folder rather than per file: a link of GoogleTest and the libraries per file was a
# third of CI's build (docs/results/2026-12-24-ci-time.md). Test names stay Suite.Name in ctest.
function(rvio_add_tests folder label)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  get_filename_component(name ${folder} NAME)
  set(name test_${name})
  add_executable(${name} ${test_sources})
  add_dependencies(${label}_tests ${name})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  rvio_target_defaults(${name})
  target_compile_definitions(${name} PRIVATE
    RVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RVIO_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    RVIO_RADVIO_EXE="$<$<TARGET_EXISTS:radvio>:$<TARGET_FILE:radvio>>")
  if(TARGET radvio)
    add_dependencies(${name} radvio)
  endif()
  set_property(GLOBAL APPEND PROPERTY RVIO_TEST_PROGRAMS ${name})
  # NO_PRETTY_VALUES: a TEST_P case is named by its instantiation's name generator alone
  # (Paper/ShortScenario.MeetsItsExpectedOutcome/forest1), without "# GetParam() = ...".
  gtest_discover_tests(${name}
    NO_PRETTY_VALUES
    PROPERTIES LABELS ${label}
    DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
rvio_add_tests(unit/base unit config process)
rvio_add_tests(unit/estimator unit estimator)
rvio_add_tests(unit/eval unit eval)
rvio_add_tests(unit/sensors unit sensors)
rvio_add_tests(unit/world unit world)
rvio_add_tests(unit/render unit render opencv_features2d)  # corner counts of rendered frames
rvio_add_tests(unit/stream unit stream)
rvio_add_tests(unit/pipeline unit pipeline)
rvio_add_tests(unit/harness unit harness)
rvio_add_tests(unit/tools unit process eval stream estimator)
# ROS 1 (docs/ros.md): the bag tests of the tools run, or check the refusal, as radvio was built
if(TARGET ros)
  rvio_add_tests(unit/ros unit ros ROS1::bag)  # the tests write damaged bags themselves
endif()
target_compile_definitions(test_tools PRIVATE RVIO_WITH_ROS=$<BOOL:${RVIO_ROS}>)
rvio_add_tests(scenario scenario process eval harness)
rvio_add_tests(slow slow process eval)
rvio_add_tests(cluster cluster process)

add_subdirectory(architecture)
