# control/: trajectory, PIDs and supervision (issue 7). Pure: no I/O, time passed in.
fsae_library(fsae_control)

# The fsae-control process: its main and the jobs it runs.
add_subdirectory(app)
