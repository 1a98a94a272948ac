# deploy/notify/: sd_notify(3) over $NOTIFY_SOCKET without libsystemd. The message builders and
# the liveness rule are pure (fsae_notify_logic); the socket and the pinger thread are I/O.
fsae_library(fsae_notify_logic
  SOURCES notify_message.cpp loop_liveness.cpp)
fsae_library(fsae_notify
  SOURCES notifier.cpp
  DEPS fsae::fsae_notify_logic fsae::fsae_rt)
