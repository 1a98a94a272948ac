# operator/: maps, the web interface and the operator link (non-RT process; issues 5 and 7).
fsae_library(fsae_operator DEPS fsae::fsae_config)
add_subdirectory(basestation)
