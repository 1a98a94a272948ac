# Golden figures (issue 16 item 2): the quick benchmarks and the replay of the committed run
# (tests/golden/run/) compared against tests/golden/figures.json. The benchmarks are built only
# in unsanitized builds (tests/CMakeLists.txt), so the check is too.
if(NOT TARGET fsae-bench-drive)
  return()
endif()

# The comparison (pure), the tool that runs the commands, and the comparison's unit tests.
fsae_library(fsae_golden SOURCES golden_figures.cpp DEPS nlohmann_json::nlohmann_json)
fsae_executable(fsae-golden
  SOURCES golden_main.cpp
  DEPS fsae::fsae_golden CLI11::CLI11)
add_dependencies(fsae-golden fsae-bench-drive fsae-bench-estimation fsae-replay)

fsae_test(golden_unit_tests
  SOURCES golden_figures_test.cpp
  DEPS fsae::fsae_golden
  LABELS unit)

# fsae-golden as a process on the replay source (under a second): passes, fails on a moved
# figure with the table, updates, names bad input.
fsae_test(golden_tool_tests
  SOURCES golden_tool_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
target_include_directories(golden_tool_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(golden_tool_tests PRIVATE
  FSAE_GOLDEN_BINARY="$<TARGET_FILE:fsae-golden>" FSAE_BIN_DIR="$<TARGET_FILE_DIR:fsae-replay>")
add_dependencies(golden_tool_tests fsae-golden)

# One CTest entry per source, so a failure names it and ctest -j can run them side by side.
# The quick forms: bench-drive about 30 s, bench-estimation about 13 s, the replay under 1 s
# (2026-12-21, 2 shared cores); the timeout leaves room for a loaded CI machine.
foreach(source bench-drive bench-estimation replay)
  add_test(NAME Golden.${source}
    COMMAND fsae-golden --bin-dir $<TARGET_FILE_DIR:fsae-bench-drive> --only ${source}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Golden.${source} PROPERTIES LABELS integration TIMEOUT 600)
endforeach()
