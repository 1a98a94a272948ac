# car/client: the one client of fsae-control's segment (and the watchdog's status), used by
# `fsae-control ctl` and fsae-operator. Host side: blocking calls, never from the loop.
fsae_library(fsae_control_client
  SOURCES command_lock.cpp control_client.cpp state_json.cpp
  DEPS fsae::fsae_ipc fsae::fsae_msg_segments fsae::fsae_rt fsae::fsae_safety
    nlohmann_json::nlohmann_json)
