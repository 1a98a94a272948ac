#include "tests/mission/brake_watch.hpp"

#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <stdexcept>

#include "rt/clock.hpp"

namespace fsae::mission {

BrakeWatch::BrakeWatch(const std::string& gpio_shm)
    : bank_(drivers::gpio::SimHardware::attach(gpio_shm, std::chrono::seconds(5))) {
  if (const auto at = bank_.find("brake_release")) {
    offset_ = *at;
    line_name_ = "brake_release";
  } else if (const auto old = bank_.find("brake_interlock")) {
    offset_ = *old;
    fail_safe_ = false;
    line_name_ = "brake_interlock";
  } else {
    throw std::runtime_error("GPIO bank " + gpio_shm +
                             " has neither a brake_release nor a brake_interlock line");
  }
  applied_since_ns_.store(read_applied() ? rt::monotonic_now_ns() : 0);
  thread_ = std::thread([this] { run(); });
}

BrakeWatch::~BrakeWatch() {
  stop_.store(true);
  thread_.join();
}

std::optional<std::int64_t> BrakeWatch::applied_since_ns() const {
  const std::int64_t t = applied_since_ns_.load();
  if (t == 0) return std::nullopt;
  return t;
}

bool BrakeWatch::read_applied() const {
  const drivers::gpio::SimLineState st = bank_.state(offset_);
  const bool active = st.requested && bank_.active(offset_);
  return fail_safe_ ? !active : active;
}

void BrakeWatch::run() {
  // Above the normal processes and below the car's RT threads (sim 60, control 80, watchdog
  // 90), so a busy machine does not delay the look; without permission it runs as it is.
  sched_param sp{};
  sp.sched_priority = 50;
  (void)pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  while (!stop_.load()) {
    const bool now_applied = read_applied();
    const bool was = applied_since_ns_.load() != 0;
    if (now_applied && !was) applied_since_ns_.store(rt::monotonic_now_ns());
    if (!now_applied && was) applied_since_ns_.store(0);
    rt::sleep_until_ns_blocking(rt::monotonic_now_ns() + 50'000);
  }
}

}  // namespace fsae::mission
