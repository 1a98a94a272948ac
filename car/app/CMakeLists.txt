# car/app: fsae-control, the process's I/O shell around the control cycle: device threads and
# rings, the RT loop, the control and safety segments, the map and saver threads, `ctl`.
fsae_library(fsae_car_app
  SOURCES loop_only_job.cpp loop_only_params.cpp safety_link_params.cpp app_params.cpp
    device_endpoints.cpp device_threads.cpp safety_watch.cpp ctl_words.cpp ctl_tool.cpp
    control_job.cpp control_report.cpp scan_publish.cpp
  DEPS fsae::fsae_rt fsae::fsae_rt_readiness fsae::fsae_ipc fsae::fsae_msg_segments
    fsae::fsae_config fsae::fsae_drivers
    fsae::fsae_control fsae::fsae_car_cycle fsae::fsae_car_run fsae::fsae_control_client
    nlohmann_json::nlohmann_json)

fsae_executable(fsae-control
  SOURCES fsae_control_main.cpp $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_notify fsae::fsae_car_app CLI11::CLI11 spdlog::spdlog)

# fsae-rtcheck: the RT readiness check (rt/readiness). Here, not in rt/, because it binds the
# very sections fsae-control binds, so it reads the car's config file unchanged.
fsae_executable(fsae-rtcheck
  SOURCES rtcheck_main.cpp
  DEPS fsae::fsae_rt_readiness fsae::fsae_car_app fsae::fsae_config CLI11::CLI11)
