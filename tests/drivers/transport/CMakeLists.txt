fsae_test(transport_tests
  SOURCES reconnect_policy_test.cpp
  DEPS fsae::fsae_drivers
  LABELS unit)

# Real ptys and loopback sockets, with back-off sleeps of a few hundred ms.
fsae_test(transport_integration_tests
  SOURCES serial_link_test.cpp tcp_link_test.cpp
  DEPS fsae::fsae_drivers Threads::Threads
  LABELS integration)
