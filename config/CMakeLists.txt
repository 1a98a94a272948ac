# config/ library: see config/README.md
fsae_library(fsae_config)
