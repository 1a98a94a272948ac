# Tests carry a CTest label: "unit" for fast tests of one part, "integration" for slower suites
# that run processes, threads or sockets together. Benchmarks are built here but are not tests.
add_subdirectory(config)
add_subdirectory(ipc)
add_subdirectory(rt)
add_subdirectory(drivers)
add_subdirectory(fuzz)
# Benchmarks print figures from optimised code; sanitizer builds would only build them slowly.
if(NOT FSAE_SANITIZED)
  add_subdirectory(bench)
endif()
add_subdirectory(sim)
add_subdirectory(safety)
# TSan looks for data races, and these libraries are pure and single-threaded (style.md §1):
# their tests run in the Release and ASan+UBSan builds, not again under TSan (CI time).
if(NOT FSAE_BUILD_TYPE_UPPER STREQUAL "TSAN")
  add_subdirectory(estimation)
  add_subdirectory(control)
endif()
