# Benchmarks: built with the tests, never registered with CTest (their figures are not
# pass/fail on a shared VM). Output lands in <build>/bin/.
fsae_executable(fsae-bench-ring
  SOURCES bench_ring.cpp
  DEPS fsae::fsae_ipc fsae::fsae_config Boost::headers CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
add_subdirectory(parsers)
add_subdirectory(estimation)
add_subdirectory(drive)
