fsae_library(fsae_ipc DEPS Threads::Threads)
