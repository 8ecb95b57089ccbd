# Tests: one GoogleTest executable per *_test.cpp. The folder gives the ctest label:
#   unit/      fast, no rendering of whole flights  (CI)
#   scenario/  short cut-down scenario runs          (CI)
#   slow/      full-length scenarios                 (on demand: ctest --preset all)
include(GoogleTest)

# Each label also gets a target building just its tests: `cmake --build ... --target unit_tests`
# (the sanitizer build of CI builds only what the unit label runs).
function(rvio_add_tests folder label)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  add_custom_target(${label}_tests)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    add_dependencies(${label}_tests ${name})
    target_link_libraries(${name} PRIVATE sim sensors scenes eval estimator GTest::gtest_main
                                          GTest::gmock)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    rvio_target_defaults(${name})
    target_compile_definitions(${name} PRIVATE
      RVIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      RVIO_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
      RVIO_RADVIO_EXE="$<$<TARGET_EXISTS:radvio>:$<TARGET_FILE:radvio>>")
    if(TARGET radvio)
      add_dependencies(${name} radvio)
    endif()
    gtest_discover_tests(${name}
      PROPERTIES LABELS ${label}
      DISCOVERY_TIMEOUT 60
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
rvio_add_tests(unit unit)
rvio_add_tests(scenario scenario)
rvio_add_tests(slow slow)

# The estimator stays independent of the simulator: no include of MuJoCo, OSMesa, sim, sensors,
# scenes or eval headers anywhere under estimator/, and no such link in its CMakeLists.
add_test(NAME architecture.estimator_is_simulator_free
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/unit/architecture_check.cmake)
set_tests_properties(architecture.estimator_is_simulator_free PROPERTIES LABELS unit)
