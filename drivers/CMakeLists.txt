# drivers/: transports, wire-protocol parsers, reader threads and GPIO backends (issue 3).
# Two libraries, so the layering is the build's, not a convention:
# - fsae_drivers_parsers: the pure protocol code (bytes in, messages out, no file descriptor,
#   thread or clock), that also runs on capture files and under the fuzzers: nmea, xsens, ibeo,
#   lowlevel and the parser counters. It depends on config (parameters) and nlohmann-json (the
#   fsae-decode faces) only.
# - fsae_drivers: transports, GPIO, captures and reader threads, on the parsers, ipc and rt.
# Each protocol's folder adds its sources with target_sources(...).
add_library(fsae_drivers_parsers STATIC parser_counters.cpp)
target_include_directories(fsae_drivers_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsae_drivers_parsers PUBLIC fsae::fsae_config nlohmann_json::nlohmann_json)
fsae_strict_warnings(fsae_drivers_parsers)
add_library(fsae::fsae_drivers_parsers ALIAS fsae_drivers_parsers)

add_library(fsae_drivers STATIC)
target_include_directories(fsae_drivers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsae_drivers PUBLIC fsae::fsae_drivers_parsers fsae::fsae_ipc fsae::fsae_rt
  fsae::fsae_config)
fsae_strict_warnings(fsae_drivers)
add_library(fsae::fsae_drivers ALIAS fsae_drivers)

foreach(part nmea xsens ibeo lowlevel transport gpio capture reader)
  add_subdirectory(${part})
endforeach()

# fsae-decode (not in fuzz builds, which compile only the parsers).
if(NOT FSAE_FUZZ)
  add_subdirectory(app)
endif()
