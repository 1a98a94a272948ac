# car/cycle: the one control cycle (ControlCycle) and what it is built from (CycleConfig).
# Pure: no clock, no I/O, no threads; fsae-control, the benchmarks, the closed-loop tests and
# fsae-replay all step it.
fsae_library(fsae_car_cycle
  SOURCES control_cycle.cpp cycle_commands.cpp cycle_config.cpp cycle_maps.cpp lap_closing.cpp
  DEPS fsae::fsae_car_adapt fsae::fsae_msg fsae::fsae_estimation fsae::fsae_control
       fsae::fsae_drivers_parsers fsae::fsae_config)
