// fsae-bench-operator --jitter: does fsae-operator serving CLIENTS live consoles disturb the
// control loop? The real fsae-sim and fsae-control (at the config's RT priorities, as
// deployed) run throughout; fsae-operator is started with CLIENTS SSE readers for one phase
// and stopped for the next, ROUNDS times each, alternating so that the machine's own drift
// falls on both sides alike. The loop's figures come from the run's cycles.bin (its wake-up
// latency per cycle, and a deadline miss where the work ended after the next release, by
// rt::plan_next_release), split by phase. Issue 14's target: wake-up p99 and misses with the
// operator within 1.05x of without.
//
// CPUs as deployed (design.md; issue 15's fsae-rtcheck): the loop on the last CPU (loop.cpu),
// everything else (fsae-operator, the simulated car's hardware, and these SSE clients, which
// stand for browsers on the operator's laptop) on the others. `shared_cpus` leaves every
// process free to run anywhere, to show what an unreserved CPU costs.
#include "tests/operator/bench_operator_jitter.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "car/run/run_files.hpp"
#include "rt/clock.hpp"
#include "rt/cycle_timing.hpp"
#include "rt/latency_histogram.hpp"
#include "tests/operator/operator_rig.hpp"

namespace fsae::op::test {
namespace {

struct Phase {
  bool with_operator;
  std::int64_t from_ns, to_ns;
};

struct PhaseFigures {
  rt::LatencyHistogram wake{20'000};
  std::uint64_t cycles = 0, misses = 0;
};

fs::path only_run_dir(const fs::path& root) {
  for (const auto& e : fs::directory_iterator(root)) {
    if (e.is_directory()) return e.path();
  }
  throw std::runtime_error("no run directory under " + root.string());
}

void print(const char* what, const PhaseFigures& f) {
  const rt::LatencySummary s = f.wake.summary();
  std::printf("  %-28s %7llu cycles  wake p50 %5.0f us  p99 %5.0f us  max %6.0f us  misses %llu\n",
              what, static_cast<unsigned long long>(f.cycles), s.p50_us, s.p99_us, s.max_us,
              static_cast<unsigned long long>(f.misses));
}

}  // namespace

int run_jitter_benchmark(double phase_s, int clients, int rounds, bool shared_cpus) {
  const int cpus = static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN));
  const int rt_cpu = cpus - 1;
  std::vector<std::string> sets;
  if (!shared_cpus && cpus > 1) {
    // Children inherit this mask; fsae-control then moves its loop thread onto rt_cpu.
    cpu_set_t others;
    CPU_ZERO(&others);
    for (int c = 0; c < rt_cpu; ++c) CPU_SET(c, &others);
    if (::sched_setaffinity(0, sizeof others, &others) != 0) {
      std::perror("fsae-bench-operator --jitter: sched_setaffinity");
      return 2;
    }
    sets.push_back("loop.cpu=" + std::to_string(rt_cpu));
  }
  Rig rig;
  std::vector<Phase> phases;
  try {
    rig.start_car("config/scenarios/paper-loop.toml", CarPriorities::config, sets);
    std::this_thread::sleep_for(std::chrono::seconds(2));  // past start-up's page faults
    for (int r = 0; r < rounds; ++r) {
      for (const bool with : {false, true}) {
        std::vector<std::thread> readers;
        if (with) {
          rig.start_operator();
          Console console(rig.port());
          if (console.login(kPassword).status != 200) throw std::runtime_error("login failed");
          for (int c = 0; c < clients; ++c) {
            readers.emplace_back([console, phase_s] {
              read_sse_blocking(console, phase_s + 1.0,
                                [](const std::string&, const nlohmann::json&, std::int64_t) {});
            });
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(500));  // every client reading
        }
        const std::int64_t from = rt::monotonic_now_ns();
        std::this_thread::sleep_for(std::chrono::duration<double>(phase_s));
        phases.push_back({with, from, rt::monotonic_now_ns()});
        for (auto& t : readers) t.join();
        if (with) rig.kill_operator();
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-bench-operator --jitter: %s\n", e.what());
    return 2;
  }
  const car::CycleLog log = car::read_cycle_log(only_run_dir(rig.dir() / "runs") / "cycles.bin");
  // Releases sit on the loop's grid, so the smallest gap is the period and a larger one is a
  // skipped release (counted as a miss with the cycle before it).
  std::int64_t nominal_ns = INT64_MAX;
  for (std::size_t i = 1; i < log.cycles.size(); ++i) {
    const std::int64_t gap = log.cycles[i].release_ns - log.cycles[i - 1].release_ns;
    if (gap > 0) nominal_ns = std::min(nominal_ns, gap);
  }
  PhaseFigures without, with;
  for (std::size_t i = 1; i + 1 < log.cycles.size(); ++i) {
    const msg::CycleRecord& c = log.cycles[i];
    const std::int64_t period_ns = log.cycles[i + 1].release_ns - c.release_ns;
    for (const Phase& p : phases) {
      if (c.release_ns < p.from_ns || c.release_ns >= p.to_ns) continue;
      PhaseFigures& f = p.with_operator ? with : without;
      ++f.cycles;
      f.wake.record_ns(c.wake_ns - c.release_ns);
      const bool missed = rt::plan_next_release(c.release_ns, c.wake_ns + c.compute_ns, nominal_ns)
                              .deadline_missed ||
                          period_ns > nominal_ns;
      if (missed) ++f.misses;
    }
  }
  std::printf(
      "fsae-bench-operator --jitter: %d rounds of %.0f s without and %.0f s with "
      "fsae-operator serving %d SSE clients (control at the config's RT priorities; %s)\n",
      rounds, phase_s, phase_s, clients,
      sets.empty()
          ? "every process on every CPU"
          : ("the loop on CPU " + std::to_string(rt_cpu) + ", everything else on the others")
                .c_str());
  print("without fsae-operator:", without);
  print("with fsae-operator:", with);
  const double p99_without = without.wake.summary().p99_us;
  const double p99_with = with.wake.summary().p99_us;
  std::printf("  wake p99 ratio (with / without): %.3f (target <= 1.05); misses %llu vs %llu\n",
              p99_without > 0 ? p99_with / p99_without : 0.0,
              static_cast<unsigned long long>(with.misses),
              static_cast<unsigned long long>(without.misses));
  return 0;
}

}  // namespace fsae::op::test
