# car/replay: fsae-replay, a run directory's captures through the same parsers, routers and
# control cycle as fsae-control, every cycle compared bit for bit (library + thin main).
fsae_library(fsae_car_replay
  SOURCES replay.cpp replay_streams.cpp
  DEPS fsae::fsae_car_app fsae::fsae_car_run fsae::fsae_car_cycle nlohmann_json::nlohmann_json)

fsae_executable(fsae-replay
  SOURCES fsae_replay_main.cpp
  DEPS fsae::fsae_car_replay CLI11::CLI11)
