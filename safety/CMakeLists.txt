# safety/: the supervisor state machine and interlocks (issue 5). Pure: no I/O, time passed in.
fsae_library(fsae_safety)
