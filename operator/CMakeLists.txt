# operator/: fsae-operator, maps, the web interface and the operator link (non-RT process).
fsae_library(fsae_operator DEPS fsae::fsae_config)
