# drivers/: transports, wire-protocol parsers, reader threads and GPIO backends (issue 3).
# One library; each protocol's folder adds its sources with target_sources(fsae_drivers ...).
# Parsers are pure (bytes in, messages out, no file descriptors), so they also run on capture
# files and under the fuzzers.
add_library(fsae_drivers STATIC parser_counters.cpp)
target_include_directories(fsae_drivers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsae_drivers PUBLIC fsae::fsae_ipc fsae::fsae_rt fsae::fsae_config)
fsae_strict_warnings(fsae_drivers)
add_library(fsae::fsae_drivers ALIAS fsae_drivers)

# Protocol and transport folders, each optional until it exists.
foreach(part transport nmea xsens ibeo lowlevel gpio capture reader)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
target_link_libraries(fsae_drivers PUBLIC nlohmann_json::nlohmann_json)

# fsae-decode (not in fuzz builds, which compile only the parsers).
if(NOT FSAE_FUZZ)
  add_subdirectory(app)
endif()
