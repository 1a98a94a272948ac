# fsae-bench-parsers: built once every protocol provides its bench_<proto>() source.
set(_fsae_parser_benches nmea xsens ibeo lowlevel)
set(_fsae_bench_sources bench_parsers_main.cpp)
set(_fsae_all_benches ON)
foreach(p ${_fsae_parser_benches})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${p}_bench.cpp)
    list(APPEND _fsae_bench_sources ${p}_bench.cpp)
  else()
    set(_fsae_all_benches OFF)
  endif()
endforeach()
if(_fsae_all_benches)
  fsae_executable(fsae-bench-parsers
    SOURCES ${_fsae_bench_sources} $<TARGET_OBJECTS:fsae_alloc_guard>
    DEPS fsae::fsae_drivers fsae::fsae_config CLI11::CLI11 nlohmann_json::nlohmann_json)
endif()
