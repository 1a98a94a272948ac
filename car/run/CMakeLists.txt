# car/run: the run directory (config, maps, captures, cycle and event logs, summary) and the one
# non-RT thread that writes it; the rings the readers and the loop fill for it; the routers the
# readers and fsae-replay share (stream_routers.hpp).
fsae_library(fsae_car_run
  SOURCES run_writer.cpp run_files.cpp
  DEPS fsae::fsae_drivers fsae::fsae_msg fsae::fsae_ipc)
