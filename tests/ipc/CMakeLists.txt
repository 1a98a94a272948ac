# ipc tests. Suite names start with "ipc_" so `ctest -R ipc` selects them (gtest_discover_tests
# names CTest entries Suite.Test, not after the binary).
fsae_test(ipc_tests
  SOURCES spsc_ring_test.cpp seqlock_test.cpp shm_segment_test.cpp
  DEPS fsae::fsae_ipc
  LABELS unit)

# Threads and forked processes spinning on each other: slower, and run under TSan in CI.
fsae_test(ipc_integration_tests
  SOURCES ring_stress_test.cpp seqlock_stress_test.cpp shm_process_test.cpp
  DEPS fsae::fsae_ipc Threads::Threads
  LABELS integration
  TIMEOUT 300)
