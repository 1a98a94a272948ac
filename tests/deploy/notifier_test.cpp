// Notifier and LivenessPinger over a real datagram socket the test owns.
#include "deploy/notify/notifier.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "tests/deploy/notify_receiver.hpp"

namespace fsae::deploy {
namespace {

std::string socket_path(const char* tag) {
  return (std::filesystem::temp_directory_path() /
          ("fsae_notify_" + std::string(tag) + "_" + std::to_string(::getpid())))
      .string();
}

struct Env {
  Env(const std::string& socket, const char* usec) {
    ::setenv("NOTIFY_SOCKET", socket.c_str(), 1);
    if (usec != nullptr) ::setenv("WATCHDOG_USEC", usec, 1);
  }
  ~Env() {
    ::unsetenv("NOTIFY_SOCKET");
    ::unsetenv("WATCHDOG_USEC");
  }
};

TEST(Notifier, WithoutNotifySocketItIsANoOp) {
  ::unsetenv("NOTIFY_SOCKET");
  const Notifier n = Notifier::from_environment();
  EXPECT_FALSE(n.enabled());
  EXPECT_EQ(n.ping_interval_ns(), 0);
  EXPECT_TRUE(n.send_blocking(ready_message("")));
}

TEST(Notifier, ReadyArrivesFromThisProcess) {
  test::NotifyReceiver rx(socket_path("ready"));
  const Env env(rx.path(), "400000");
  const Notifier n = Notifier::from_environment();
  ASSERT_TRUE(n.enabled());
  EXPECT_EQ(n.ping_interval_ns(), 200'000'000);
  ASSERT_TRUE(n.send_blocking(ready_message("up")));
  const auto got = rx.receive_blocking(5000);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->text, "READY=1\nSTATUS=up\n");
  EXPECT_EQ(got->pid, ::getpid());
}

TEST(Notifier, AMalformedVariableIsAnErrorNamingIt) {
  const Env env("relative/path", nullptr);
  try {
    (void)Notifier::from_environment();
    FAIL() << "a relative NOTIFY_SOCKET was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("NOTIFY_SOCKET"), std::string::npos) << e.what();
  }
}

TEST(LivenessPinger, PingsWhileTheCounterAdvancesAndStopsWhenItStalls) {
  test::NotifyReceiver rx(socket_path("pinger"));
  const Env env(rx.path(), "80000");  // 80 ms timeout: a ping every 40 ms, a sample every 20
  const Notifier n = Notifier::from_environment();
  std::atomic<std::uint64_t> cycle{0};
  std::atomic<bool> advance{true};
  std::thread loop([&] {
    while (advance.load()) {
      cycle.fetch_add(1);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  LivenessPinger pinger(n, 0, [&] {
    return std::optional<LoopSample>(LoopSample{cycle.load(), 0});
  });
  int pings = 0;
  while (pings < 3) {
    const auto got = rx.receive_blocking(10000);
    ASSERT_TRUE(got) << "no WATCHDOG=1 while the loop advanced";
    EXPECT_EQ(got->text, "WATCHDOG=1\n");
    ++pings;
  }
  advance.store(false);
  loop.join();
  // The first sample after the stall may still see an advance; once two more have been taken
  // that ping (if any) is sent, and from then on a stalled loop earns nothing.
  const auto wait_samples = [&](std::uint64_t count) {
    while (pinger.samples() < count) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  };
  wait_samples(pinger.samples() + 2);
  while (rx.receive_blocking(0)) {
  }
  const std::uint64_t before = pinger.pings();
  wait_samples(pinger.samples() + 5);
  EXPECT_EQ(pinger.pings(), before) << "a stalled loop was pinged";
  EXPECT_FALSE(rx.receive_blocking(0)) << "a stalled loop was pinged";
}

}  // namespace
}  // namespace fsae::deploy
