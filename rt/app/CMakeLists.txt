# fsae-jitter-report: summarises and compares latency histograms (ours vs cyclictest).
fsae_executable(fsae-jitter-report
  SOURCES jitter_report_main.cpp
  DEPS fsae::fsae_rt fsae::fsae_config CLI11::CLI11 nlohmann_json::nlohmann_json)
