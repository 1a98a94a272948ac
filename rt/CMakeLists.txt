fsae_library(fsae_rt DEPS fsae::fsae_ipc Threads::Threads)
