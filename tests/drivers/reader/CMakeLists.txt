# Readers, the low-level writer and device start-up against ptys speaking the protocols.
fsae_test(reader_integration_tests
  SOURCES lowlevel_reader_test.cpp gps_reader_test.cpp imu_reader_test.cpp
    lidar_reader_test.cpp
  DEPS fsae::fsae_drivers
  LABELS integration)

fsae_test(reader_tests
  SOURCES reader_params_test.cpp lowlevel_send_policy_test.cpp
  DEPS fsae::fsae_drivers
  LABELS unit)
