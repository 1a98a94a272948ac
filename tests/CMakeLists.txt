# Tests carry a CTest label: "unit" for fast tests of one part, "integration" for slower suites
# that run processes, threads or sockets together. Benchmarks are built here but are not tests.
# TSan looks for data races, so its build compiles only the tests that run threads, processes
# or shared memory (ipc, rt, transports, readers, GPIO, the safety and simulator processes);
# the pure, single-threaded parts (config, the parsers and their fuzz replays, the simulator's
# models, estimation, control) are tested by the Release and ASan+UBSan builds (CI time).
set(FSAE_TSAN OFF)
if(FSAE_BUILD_TYPE_UPPER STREQUAL "TSAN")
  set(FSAE_TSAN ON)
endif()

if(NOT FSAE_TSAN)
  add_subdirectory(config)
endif()
add_subdirectory(ipc)
add_subdirectory(msg)
add_subdirectory(layering)
add_subdirectory(rt)
add_subdirectory(drivers)
if(NOT FSAE_TSAN)
  add_subdirectory(fuzz)
  # Shared property suites: parsers, default-deny machines, shm layouts (issue 16).
  add_subdirectory(properties)
endif()
# Benchmarks print figures from optimised code; sanitizer builds would only build them slowly.
if(NOT FSAE_SANITIZED)
  add_subdirectory(bench)
  add_subdirectory(mission)
endif()
add_subdirectory(sim)
add_subdirectory(safety)
# fsae-basestation's joystick: evdev normalisation and the drive datagram (issue 14, Drive).
add_subdirectory(basestation)
if(NOT FSAE_TSAN)
  add_subdirectory(estimation)
  add_subdirectory(control)
endif()
# control/racing's lap-time bound, fsae-laptime, and the bound driven in the simulator.
add_subdirectory(racing)
add_subdirectory(car)  # only its threaded test under TSan
# fsae-control as a process (its pure parts as unit tests; fsae-sim + fsae-control under TSan).
add_subdirectory(car_app)
# One real run directory made once per CTest run, for the tests that read one (replay, mcap).
add_subdirectory(real_run)
# The run directory and fsae-replay (a record/replay round trip as processes).
add_subdirectory(replay)
# fsae-mcap: a run directory as MCAP, read back by our reader and by npm @mcap/core.
add_subdirectory(mcap)
# fsae-operator: its pure parts, and its API against real processes (issue 14).
add_subdirectory(operator)
# deploy/: the sd_notify helper, the units, udev rules and default configs (issue 15).
add_subdirectory(deploy)
# Golden figures: the quick benchmarks and a committed run's replay against committed values.
add_subdirectory(golden)

# A sanitizer build builds what its tests run. No test starts these three (the fault injection
# runs on the Release tree, the benchmark prints figures from optimised code, the jitter report
# summarises hardware runs), and they were among the slowest compiles of those builds (CI time,
# issue 16), so `all` leaves them out there; `--target` still builds them.
if(FSAE_SANITIZED)
  foreach(unused safety_fault_inject fsae-bench-control-step fsae-jitter-report)
    if(TARGET ${unused})
      set_target_properties(${unused} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
  endforeach()
endif()
