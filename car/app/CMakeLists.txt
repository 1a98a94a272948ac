fsae_library(fsae_car_app
  SOURCES loop_only_job.cpp loop_only_params.cpp safety_link_params.cpp device_endpoints.cpp
    ctl_words.cpp
  DEPS fsae::fsae_rt fsae::fsae_ipc fsae::fsae_msg_segments fsae::fsae_config fsae::fsae_drivers
    nlohmann_json::nlohmann_json)

fsae_executable(fsae-control
  SOURCES fsae_control_main.cpp $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_car_app CLI11::CLI11 spdlog::spdlog)
