# Warnings and helpers shared by every target of ours (never applied to third-party code).

function(rvio_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  target_compile_features(${target} PUBLIC cxx_std_17)
endfunction()

# rvio_library(NAME [SOURCES dir] [INCLUDE dir] PUBLIC_DEPS ... PRIVATE_DEPS ...):
# a static library from every .cpp under SOURCES (default src/) with its public headers under
# INCLUDE (default include/), both relative to the calling CMakeLists.txt. The dependencies named
# here are the library's whole allowed set: test/architecture/check.cmake compares them, and every
# #include of the library's files, against the dependency direction in docs/architecture.md.
function(rvio_library name)
  cmake_parse_arguments(ARG "" "SOURCES;INCLUDE" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES src)
  endif()
  if(NOT ARG_INCLUDE)
    set(ARG_INCLUDE include)
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SOURCES}/*.cpp)
  add_library(${name} STATIC ${sources})
  add_library(rvio::${name} ALIAS ${name})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${ARG_INCLUDE}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  rvio_target_defaults(${name})
  set_property(GLOBAL APPEND PROPERTY RVIO_LIBRARIES ${name})
endfunction()
