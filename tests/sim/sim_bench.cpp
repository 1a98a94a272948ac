// How much faster than real time the simulated car runs in process, and what one lidar scan
// costs (the scan runs on its own thread in fsae-sim; at 12.5 Hz its budget is 80 ms).
// Figures: real_time_factor = simulated seconds per wall second (baseline: 1.0 = real time).
#include <benchmark/benchmark.h>

#include <chrono>

#include "sim/world/sim_world.hpp"

namespace fsae::sim {
namespace {

void run_world(benchmark::State& state, const char* scenario, bool lidar) {
  const Scenario s = load_scenario(std::string("config/scenarios/") + scenario + ".toml");
  SimWorld world(s, safety_hardware_section().defaults(), lidar);
  world.power_on(0);
  SupervisorLines lines{true, false, false, false};
  std::string out;
  double simulated_s = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {  // one simulated second per iteration
      if (i % 20 == 0) lines.alive_level = !lines.alive_level;
      world.set_supervisor_lines(lines);
      world.step_to(world.now_ns() + SimWorld::kTickNs);
      for (const Device d : {Device::gps, Device::imu, Device::lowlevel, Device::lidar}) {
        world.take_output(d, out);
        benchmark::DoNotOptimize(out.data());
      }
    }
    simulated_s += 1.0;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["real_time_factor"] = simulated_s / wall_s;
}

void BM_PaperLoopNoLidar(benchmark::State& state) {
  run_world(state, "paper-loop", false);
}
void BM_PaperLoopWithLidar(benchmark::State& state) {
  run_world(state, "paper-loop", true);
}
void BM_AutocrossWithLidar(benchmark::State& state) {
  run_world(state, "autocross", true);
}

void BM_LidarScan(benchmark::State& state) {
  const Scenario s = load_scenario("config/scenarios/grass-road.toml");
  LidarRaycaster caster(s.lidar, s.track, s.obstacles);
  Rng rng(1);
  std::vector<LidarHit> hits;
  for (auto _ : state) {
    caster.scan({0, 0, M_PI / 2}, 0.25, rng, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  state.counters["points"] = static_cast<double>(hits.size());
}

BENCHMARK(BM_PaperLoopNoLidar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperLoopWithLidar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AutocrossWithLidar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LidarScan)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fsae::sim

BENCHMARK_MAIN();
