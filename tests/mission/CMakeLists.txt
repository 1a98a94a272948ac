# fsae-mission: the mission end to end, as processes (issue 13 item 9), behind scripts/mission.
# Not built in sanitizer builds (it times real processes, like the benchmarks).
fsae_executable(fsae-mission
  SOURCES mission_main.cpp mission.cpp kills.cpp loop_figures.cpp car_rig.cpp run_settings.cpp
    truth_tail.cpp brake_watch.cpp lowlevel_link.cpp laps.cpp report.cpp replays.cpp
    centre_line_map.cpp trips.cpp
    ${PROJECT_SOURCE_DIR}/tests/bench/drive/path_distance.cpp
  DEPS fsae::fsae_sim_app fsae::fsae_watchdog_io fsae::fsae_msg_segments fsae::fsae_rt
    fsae::fsae_safety fsae::fsae_control CLI11::CLI11 nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
    Threads::Threads PkgConfig::SODIUM)
set_target_properties(fsae-mission PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(fsae-mission fsae-sim fsae-watchdog fsae-basestation fsae-control fsae-bench-drive
  fsae-replay)

# The quick mission as an integration test (scripts/test runs it): record a lap, two laps,
# STOP, four kills, then every run directory replayed. --functional: what the car did is
# judged (every step ran, laps finished, every stop and kill at rest, every replay
# bit-identical); the timed targets are printed, not judged, since a loaded CI machine moves
# them (scripts/mission judges them). No in-process benchmark alongside: its figure is timed.
add_test(NAME Mission.Quick
  COMMAND fsae-mission --quick --functional --no-inprocess --run-root ${CMAKE_BINARY_DIR}/mission-runs
    --json ${CMAKE_BINARY_DIR}/mission-runs/last-quick.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Mission.Quick PROPERTIES LABELS integration TIMEOUT 420)

# The same at race pace (issue 17 item 6; docs/mission.md): fsae-control on config/race.toml,
# every stop and kill at rest and tripped by its own reason (2 m 45 s on 2 loaded cores).
add_test(NAME Mission.Race
  COMMAND fsae-mission --quick --race --functional --no-inprocess
    --run-root ${CMAKE_BINARY_DIR}/mission-runs --json ${CMAKE_BINARY_DIR}/mission-runs/last-race.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Mission.Race PROPERTIES LABELS integration TIMEOUT 420)

fsae_test(mission_tests
  SOURCES laps_test.cpp trips_test.cpp laps.cpp report.cpp trips.cpp ${PROJECT_SOURCE_DIR}/tests/bench/drive/path_distance.cpp
  DEPS fsae::fsae_sim nlohmann_json::nlohmann_json
  LABELS unit)
