# libFuzzer targets, one per parser of a user file (docs/fuzzing.md). The `fuzz` preset builds
# them with clang: every library with -fsanitize=fuzzer-no-link,address,undefined (coverage and
# the sanitizers), the targets linked with -fsanitize=fuzzer (libFuzzer's main). `tools/fuzz`
# builds the `fuzzers` target and runs each on its corpus, fuzz/corpus/<target>/.
#
# Only the parsers' libraries are built (config, estimator, eval, sensors, stream): the scenario
# loader lives in `harness`, which links MuJoCo, so its YAML layer (rvio::config) is fuzzed by
# `yaml_config` on the scenario files instead.
add_custom_target(fuzzers)

# rvio_fuzzer(NAME SOURCE TARGET_NUMBER LIBS...): the program fuzz_NAME, SOURCE compiled with
# RVIO_FUZZ_TARGET=TARGET_NUMBER (one source serves the targets of one library).
function(rvio_fuzzer name source number)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(fuzz_${name} PRIVATE RVIO_FUZZ_TARGET=${number})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  rvio_target_defaults(fuzz_${name})
  add_dependencies(fuzzers fuzz_${name})
endfunction()

rvio_fuzzer(yaml_config config_fuzzers.cpp 0 config)
rvio_fuzzer(estimator_config config_fuzzers.cpp 1 estimator)
rvio_fuzzer(tum eval_fuzzers.cpp 0 eval)
rvio_fuzzer(metrics_json eval_fuzzers.cpp 1 eval)
# The CSV and PNG targets compile their parsers' sources themselves instead of linking `stream`:
# its dependency on the estimator is most of the fuzz build's time. The YAML targets link it.
set(stream_src ${PROJECT_SOURCE_DIR}/sim/src/stream)
set(stream_includes ${PROJECT_SOURCE_DIR}/sim/include ${PROJECT_SOURCE_DIR}/sensors/include
    ${PROJECT_SOURCE_DIR}/estimator/include)
set(number 0)
foreach(name imu_csv camera_csv radar_csv groundtruth_csv camchain_yaml imu_yaml radar_yaml
        dataset_yaml png)
  if(name MATCHES "_yaml$")
    rvio_fuzzer(${name} dataset_fuzzers.cpp ${number} stream)
  else()
    rvio_fuzzer(${name} dataset_fuzzers.cpp ${number} core config PkgConfig::LIBDEFLATE
                opencv_imgcodecs)
    target_sources(fuzz_${name} PRIVATE ${stream_src}/dataset_csv.cpp
                   ${stream_src}/gray_png_decoder.cpp)
    target_include_directories(fuzz_${name} PRIVATE ${stream_includes})
  endif()
  math(EXPR number "${number} + 1")
endforeach()
