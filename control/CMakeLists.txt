fsae_library(fsae_control)
