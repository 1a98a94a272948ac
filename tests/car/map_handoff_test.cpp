// The map double buffer across threads, as fsae-control uses it: the non-RT thread validates and
// prepares maps (offer_map_blocking) while the loop steps; every offer is taken at a cycle
// boundary whole, never half-written (the TSan build checks the hand-off for races).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "tests/car/cycle_harness.hpp"

namespace fsae::car::test {
namespace {

TEST(CarMapHandoff, MapsOfferedFromAnotherThreadAreSwappedInWhole) {
  ScriptedCar car;
  std::atomic<bool> done{false};
  std::atomic<std::uint32_t> offered{0};
  std::thread operator_side([&] {
    std::uint32_t generation = 0;
    while (!done.load(std::memory_order_acquire) && generation < 200) {
      // Each map's waypoint count is its generation's, so a half-written one would show.
      msg::Map m = ScriptedCar::straight_map();
      m.waypoint_count = 2 + generation % 30;
      if (car.cycle.offer_map_blocking(m, generation + 1).empty()) {
        offered.store(++generation, std::memory_order_release);
      } else {
        std::this_thread::yield();  // busy: the loop has not taken the last one yet
      }
    }
  });
  std::uint32_t seen = 0, swaps = 0;
  for (int i = 0; i < 200'000 && seen < 200; ++i) {
    const CycleOutputs& out = car.step();
    if (out.state.map_generation != seen) {
      seen = out.state.map_generation;
      ++swaps;
      EXPECT_EQ(out.state.waypoints, 2 + (seen - 1) % 30) << "generation " << seen;
    }
    if (i % 16 == 0) std::this_thread::yield();
  }
  done.store(true, std::memory_order_release);
  operator_side.join();
  seen = car.step().state.map_generation;  // an offer made as the loop ended goes in now
  EXPECT_EQ(seen, offered.load());
  EXPECT_GT(swaps, 10U);
}

}  // namespace
}  // namespace fsae::car::test
