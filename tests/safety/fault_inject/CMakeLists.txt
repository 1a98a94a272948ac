# The fault-injection harness of scripts/fault-inject (not a unit test: it runs for minutes in
# its full form). It uses sim::SafetyHardware as the external hardware watchdog.
add_executable(safety_fault_inject fault_inject_main.cpp bench.cpp udp_proxy.cpp)
target_link_libraries(safety_fault_inject PRIVATE fsae::fsae_watchdog_io fsae::fsae_sim
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads PkgConfig::SODIUM)
fsae_strict_warnings(safety_fault_inject)
set_target_properties(safety_fault_inject PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(safety_fault_inject fsae-watchdog fsae-basestation safety_control_standin)
