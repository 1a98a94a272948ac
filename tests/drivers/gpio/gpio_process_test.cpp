// The simulated backend across fork: our side in the parent, the "hardware side" in a child
// with its own mapping. Each wait gives up after 2 s so a broken build fails quickly.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "drivers/gpio/gpio_sim.hpp"
#include "shm_name.hpp"

namespace fsae::drivers::gpio {
namespace {

using namespace std::chrono_literals;

const std::vector<std::string> kNames = {"trip_relay", "alarm", "dash_estop"};

template <class Pred>
bool wait_for(Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(100us);
  }
  return true;
}

int exit_status(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST(GpioSimProcess, OutputSeenAndInputDrivenAcrossFork) {
  test::ShmName shm;
  SimHardware hw = SimHardware::create(shm.name, kNames);
  SimChip chip(shm.name);
  LineRequest out;
  out.line_name = "trip_relay";
  out.direction = Direction::output;
  const LineHandle relay = chip.request(out);
  LineRequest in;
  in.line_name = "dash_estop";
  in.active_low = true;
  const LineHandle estop = chip.request(in);
  ASSERT_TRUE(hw.drive(2, true));  // released (active-low input)

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The hardware side: no gtest here, only exit codes.
    try {
      SimHardware side = SimHardware::attach(shm.name, 1000ms);
      if (!wait_for([&] { return side.level(0); })) _exit(1);
      if (side.drive(0, false)) _exit(2);   // our side owns that output
      if (!side.drive(2, false)) _exit(3);  // press the dash e-stop
      if (!wait_for([&] { return !side.level(0); })) _exit(4);
      if (side.state(0).changes != 2 || side.state(0).owner_pid != ::getppid()) _exit(5);
      _exit(0);
    } catch (...) {
      _exit(6);
    }
  }
  EXPECT_TRUE(chip.set(relay, true));
  EXPECT_TRUE(wait_for([&] { return chip.get(estop) == true; }));
  EXPECT_TRUE(chip.set(relay, false));
  EXPECT_EQ(exit_status(child), 0);
}

TEST(GpioSimProcess, ClaimOfADeadProcessIsTakenOver) {
  test::ShmName shm;
  SimHardware hw = SimHardware::create(shm.name, kNames);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      SimChip chip(shm.name);
      LineRequest r;
      r.line_name = "alarm";
      r.direction = Direction::output;
      (void)chip.request(r);
      _exit(0);  // dies without releasing: no destructors run
    } catch (...) {
      _exit(1);
    }
  }
  ASSERT_EQ(exit_status(child), 0);
  EXPECT_EQ(hw.state(1).owner_pid, child);
  SimChip chip(shm.name);
  LineRequest r;
  r.line_name = "alarm";
  r.direction = Direction::output;
  EXPECT_NO_THROW((void)chip.request(r));
  EXPECT_EQ(hw.state(1).owner_pid, ::getpid());
}

}  // namespace
}  // namespace fsae::drivers::gpio
