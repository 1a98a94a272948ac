# Tests carry a CTest label: "unit" for fast tests of one part, "integration" for slower suites
# that run processes, threads or sockets together. Benchmarks are built here but are not tests.
add_subdirectory(config)
add_subdirectory(ipc)
add_subdirectory(rt)
add_subdirectory(drivers)
add_subdirectory(fuzz)
add_subdirectory(bench)
add_subdirectory(sim)
add_subdirectory(safety)
add_subdirectory(estimation)
add_subdirectory(control)
