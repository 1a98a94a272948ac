// fsae-bench-operator: a benchmark, not a test. The real fsae-sim, fsae-control and
// fsae-operator (tests/operator's Rig); CLIENTS live SSE clients read /api/events for SECONDS.
// Prints fsae-operator's CPU use (% of one core, from /proc/PID/stat) and the latency from the
// vehicle state's stamp (control's cycle release, CLOCK_MONOTONIC) to its SSE event's arrival
// at a client: p50, p99, max. Issue 14's targets: CPU <= 5 % with two clients; state -> drawn
// p99 <= 100 ms (this measures up to the client's socket, not the browser's paint).
//   fsae-bench-operator [SECONDS=20] [CLIENTS=2]
//   fsae-bench-operator --jitter [PHASE_S=10] [CLIENTS=10] [ROUNDS=3] [--shared-cpus]
//   (bench_operator_jitter.cpp: the loop with and without the operator serving CLIENTS)
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "rt/clock.hpp"
#include "tests/operator/bench_operator_jitter.hpp"
#include "tests/operator/operator_rig.hpp"

namespace {

using fsae::op::test::Console;
using fsae::op::test::Rig;

// utime + stime of a process, in seconds (fields 14 and 15 of /proc/PID/stat).
double cpu_s(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string f;
  double ticks = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i >= 14) ticks += std::stod(f);
  }
  return ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--jitter") {
    const bool shared = std::string(argv[argc - 1]) == "--shared-cpus";
    const int n = shared ? argc - 1 : argc;
    const double phase_s = n > 2 ? std::atof(argv[2]) : 10.0;
    const int clients = n > 3 ? std::atoi(argv[3]) : 10;
    const int rounds = n > 4 ? std::atoi(argv[4]) : 3;
    if (!(phase_s > 0) || clients < 1 || clients > 64 || rounds < 1) {
      std::fprintf(
          stderr,
          "usage: fsae-bench-operator --jitter [PHASE_S > 0] [CLIENTS 1..64] [ROUNDS >= 1]\n");
      return 2;
    }
    return fsae::op::test::run_jitter_benchmark(phase_s, clients, rounds, shared);
  }
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  const int clients = argc > 2 ? std::atoi(argv[2]) : 2;
  if (!(seconds > 0) || clients < 1 || clients > 64) {
    std::fprintf(stderr, "usage: fsae-bench-operator [SECONDS > 0] [CLIENTS 1..64]\n");
    return 2;
  }
  Rig rig;
  try {
    rig.start_car();
    rig.start_operator();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-bench-operator: %s\n", e.what());
    return 2;
  }
  Console console(rig.port());
  if (console.login(fsae::op::test::kPassword).status != 200) return 2;
  std::mutex mutex;
  std::vector<double> latency_ms;
  std::size_t events = 0;
  const double cpu0 = cpu_s(rig.operator_pid());
  const std::int64_t t0 = fsae::rt::monotonic_now_ns();
  std::vector<std::thread> readers;
  for (int c = 0; c < clients; ++c) {
    readers.emplace_back([&] {
      fsae::op::test::read_sse_blocking(
          console, seconds,
          [&](const std::string& name, const nlohmann::json& j, std::int64_t arrival_ns) {
            if (name != "state" || !j["vehicle"].is_object()) return;
            const std::int64_t stamp_ns = j["vehicle"]["stamp_ns"];
            std::lock_guard lock(mutex);
            latency_ms.push_back(static_cast<double>(arrival_ns - stamp_ns) * 1e-6);
            ++events;
          });
    });
  }
  for (auto& r : readers) r.join();
  const double wall_s = static_cast<double>(fsae::rt::monotonic_now_ns() - t0) * 1e-9;
  const double cpu_pct = 100.0 * (cpu_s(rig.operator_pid()) - cpu0) / wall_s;
  std::printf("fsae-bench-operator: %d SSE clients for %.1f s, %zu state events (%.1f Hz each)\n",
              clients, wall_s, events, static_cast<double>(events) / wall_s / clients);
  std::printf("  fsae-operator CPU: %.2f %% of one core (target <= 5 %% with two clients)\n",
              cpu_pct);
  std::printf(
      "  state stamped -> SSE event at the client: p50 %.1f ms, p99 %.1f ms, max %.1f ms "
      "(target p99 <= 100 ms to the browser)\n",
      percentile(latency_ms, 0.5), percentile(latency_ms, 0.99), percentile(latency_ms, 1.0));
  return 0;
}
