# drivers/: transports, wire-protocol parsers, reader threads and GPIO backends (issue 3).
fsae_library(fsae_drivers DEPS fsae::fsae_ipc fsae::fsae_rt)
