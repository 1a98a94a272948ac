#pragma once
// fsae-bench-operator --jitter (bench_operator_jitter.cpp): the control loop's wake-up and
// deadline misses with and without fsae-operator serving `clients` consoles.

namespace fsae::op::test {

// Prints the figures; returns 0, or 2 when the processes did not start.
// shared_cpus: no CPU reserved for the loop (else the last CPU is, as deployed).
int run_jitter_benchmark(double phase_s, int clients, int rounds, bool shared_cpus);

}  // namespace fsae::op::test
