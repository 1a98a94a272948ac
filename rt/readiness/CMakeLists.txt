# rt/readiness: is this PC ready for real-time work? Reads proc/ and sys/ under a root, no
# system calls beyond file reads, so fixture trees test it (tests/rt/readiness/).
fsae_library(fsae_rt_readiness
  SOURCES parse.cpp snapshot.cpp items_kernel.cpp items_system.cpp readiness.cpp
    readiness_params.cpp
  DEPS fsae::fsae_config
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
