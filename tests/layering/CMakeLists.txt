# The layering is checked, not kept by convention (design.md §6): the pure folders include only
# what their layer may see, and the pure libraries link no I/O target. The second test plants a
# violation and passes only when the checker names it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering.PureFoldersIncludeOnlyTheirLayer
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering.APlantedViolationIsNamed
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR}
    --inject estimation/eskf/eskf.hpp=drivers/reader/reader_thread.hpp
    --inject car/cycle/control_cycle.hpp=ipc/spsc_ring.hpp)
set_tests_properties(layering.PureFoldersIncludeOnlyTheirLayer PROPERTIES LABELS unit)
set_tests_properties(layering.APlantedViolationIsNamed PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION
  "estimation/eskf/eskf.hpp:0: includes \"drivers/reader/reader_thread.hpp\".*car/cycle/control_cycle.hpp:0: includes \"ipc/spsc_ring.hpp\".*layering: [0-9]+ violation")
