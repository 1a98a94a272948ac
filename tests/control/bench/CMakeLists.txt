# fsae-bench-control-step: control-step compute time per lateral controller (prints figures).
fsae_executable(fsae-bench-control-step
  SOURCES bench_control_step.cpp
  DEPS fsae::fsae_control CLI11::CLI11)
