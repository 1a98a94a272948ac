#pragma once
// fsae-watchdog's loop: a Watchdog::cycle() at every release of the fixed period, and, while
// it waits for the next release, each base datagram taken as it arrives, so the heartbeat
// timeout runs from the arrival on CLOCK_MONOTONIC. Reading datagrams only at the cycle put
// up to a period between the arrival and the time the watchdog believed (the trip times
// measured before and after: docs/figures.md).

#include <atomic>
#include <cstdint>

#include "rt/periodic_loop.hpp"
#include "safety/watchdog/watchdog.hpp"

namespace fsae::safety {

// Runs until stop_requested is set (checked once per cycle). Blocks the calling thread; its
// only waits are ppoll() on socket_fd with the time to the next release, or an absolute
// clock_nanosleep once the datagram budget of the interval is used up. Allocation-free.
void run_watchdog_loop_blocking(Watchdog& watchdog, int socket_fd, rt::LoopAccounting& accounting,
                                std::int64_t first_release_ns,
                                const std::atomic<bool>& stop_requested) noexcept;

}  // namespace fsae::safety
