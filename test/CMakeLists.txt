# Tests: one GoogleTest executable per *_test.cpp. The folder gives the ctest label:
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

# rvio_add_tests(FOLDER LABEL LIBS...): a test program per FOLDER/*_test.cpp linking LIBS.
function(rvio_add_tests folder label)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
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
  endforeach()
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
rvio_add_tests(scenario scenario process eval harness)
rvio_add_tests(slow slow process eval)
rvio_add_tests(cluster cluster process)

add_subdirectory(architecture)
