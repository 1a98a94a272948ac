#pragma once
// fsae-bench-operator --jitter (bench_operator_jitter.cpp): the control loop's wake-up and
// deadline misses with and without fsae-operator serving `clients` consoles.

namespace fsae::op::test {

// Prints the figures; returns 0, or 2 when the processes did not start.
int run_jitter_benchmark(double phase_s, int clients, int rounds);

}  // namespace fsae::op::test
