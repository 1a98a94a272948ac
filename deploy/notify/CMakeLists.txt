# deploy/notify/: sd_notify(3) over $NOTIFY_SOCKET without libsystemd, and journal log levels.
# The message builders and the liveness rule are pure (fsae_notify_logic); the socket, the
# pinger thread and the journal pattern are I/O (fsae_notify).
fsae_library(fsae_notify_logic
  SOURCES notify_message.cpp loop_liveness.cpp)
fsae_library(fsae_notify
  SOURCES notifier.cpp journal_log.cpp
  DEPS fsae::fsae_notify_logic fsae::fsae_rt spdlog::spdlog)
