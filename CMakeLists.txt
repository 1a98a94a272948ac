# fsae-auto: real-time high-level control for an autonomous drive-by-wire FSAE car.
# One library target per folder; executables are thin mains that land in build/bin/.
cmake_minimum_required(VERSION 3.25)
project(fsae_auto VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Release, Debug, Asan (ASan+UBSan) or Tsan" FORCE)
endif()

# ccache when installed (scripts/setup installs it): a second build of any of scripts/test's
# trees (CI again on the same machine, a rebuild after switching branches, a fresh clone)
# recompiles only what changed. Paths are taken relative to the source tree, so clones share it.
option(FSAE_CCACHE "Compile through ccache when it is installed" ON)
find_program(FSAE_CCACHE_PROGRAM ccache)
if(FSAE_CCACHE AND FSAE_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(_fsae_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${FSAE_CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_fsae_launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${_fsae_launcher})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FsaeBuildTypes)
include(FsaeTargets)
include(FsaeDependencies)

enable_testing()

# FSAE_FUZZ (clang only, scripts/fuzz): build just the parsers and their libFuzzer targets.
option(FSAE_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

# Order follows the dependency direction: config and ipc underneath, rt on them, the rest on top.
add_subdirectory(config)
add_subdirectory(ipc)
add_subdirectory(msg)
add_subdirectory(rt)
add_subdirectory(drivers)
if(FSAE_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(estimation)
add_subdirectory(control)
add_subdirectory(safety)
add_subdirectory(operator)
add_subdirectory(basestation)
add_subdirectory(sim)
add_subdirectory(car)
add_subdirectory(deploy)  # the sd_notify helper and the Debian package (scripts/package)
add_subdirectory(tests)
