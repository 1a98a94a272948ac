# sim/: vehicle dynamics and device emulators on the real wire protocols (issue 4).
fsae_library(fsae_sim DEPS fsae::fsae_config)
