# fsae-jitter-report: summarises and compares latency histograms (ours vs cyclictest).
fsae_executable(fsae-jitter-report
  SOURCES jitter_report_main.cpp
  DEPS fsae::fsae_rt fsae::fsae_config CLI11::CLI11 nlohmann_json::nlohmann_json)

# fsae-rtcheck: the RT readiness check. It links fsae-control's library for one reason: to bind
# the very sections fsae-control binds, so it reads the car's config file unchanged.
fsae_executable(fsae-rtcheck
  SOURCES rtcheck_main.cpp
  DEPS fsae::fsae_rt_readiness fsae::fsae_car_app fsae::fsae_config CLI11::CLI11)
