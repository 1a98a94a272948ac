# Helpers that give every target of ours the same standard, warnings and output place.

# Strict warnings apply to our code only; third-party headers come in as SYSTEM includes.
function(fsae_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

# fsae_library(NAME SOURCES... [DEPS ...]) : a static library for one folder.
function(fsae_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    fsae_strict_warnings(${name})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
    target_compile_features(${name} INTERFACE cxx_std_20)
  endif()
  add_library(fsae::${name} ALIAS ${name})
endfunction()

# fsae_executable(NAME SOURCES... DEPS ...) : a thin main, output in build/bin/.
function(fsae_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  fsae_strict_warnings(${name})
  if(FSAE_SANITIZED)
    # A main parses its command line once and calls into the libraries, so optimising it buys no
    # test time, while CLI11's header-only App made each main the slowest compile of the TSan
    # build (12-21 s at -O1, 2026-12-14). The libraries it links keep the build type's -O level.
    target_compile_options(${name} PRIVATE -O0)
  endif()
endfunction()

# fsae_test(NAME SOURCES... DEPS ... LABELS unit|integration [PREFIX p] [TIMEOUT s]
#           [PROPERTIES k v ...]) : a GoogleTest binary registered with CTest; each test case
# becomes its own CTest entry carrying the labels and any further test properties (a fixture).
function(fsae_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;PREFIX" "SOURCES;DEPS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  fsae_strict_warnings(${name})
  if(FSAE_BUILD_TYPE_UPPER STREQUAL "RELEASE")
    # The code under test is the libraries', which keep -O3; a test's own bodies and rigs need no
    # more than -O1, which compiles them 24 % faster (12 test units: 52.9 s of CPU against
    # 69.3 s at -O3, 2026-12-21; CI compiles ~200 of them from cold). Benchmarks are executables
    # (fsae_executable) and keep the build type's level.
    target_compile_options(${name} PRIVATE -O1)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  # PREFIX keeps CTest names apart when several binaries share one test source.
  gtest_discover_tests(${name}
    TEST_PREFIX "${ARG_PREFIX}"
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} ${ARG_PROPERTIES}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60)
endfunction()
