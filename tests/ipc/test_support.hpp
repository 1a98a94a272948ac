#pragma once
// Helpers shared by the ipc tests: unique shm names, forked children with a time limit,
// bounded spin loops and self-checking items.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include "ipc/seqlock.hpp"
#include "ipc/shm_segment.hpp"

namespace fsae::ipc {
namespace test {

// Test-only access to Seqlock internals (befriended there): fakes a writer that died between
// making the sequence odd and making it even again, which no real test can time reliably.
struct SeqlockAccess {
  template <typename T>
  static void set_sequence(Seqlock<T>& cell, std::uint64_t sequence) {
    cell.seq_.store(sequence, std::memory_order_release);
  }
};

}  // namespace test

namespace test_support {

using Clock = std::chrono::steady_clock;

// "/fsae_test_<pid>_<tag>_<n>": the pid keeps parallel test processes (ctest -j, several
// build folders) apart; n keeps the tests of one process apart.
inline std::string unique_shm_name(const std::string& tag) {
  static std::atomic<int> counter{0};
  return "/fsae_test_" + std::to_string(::getpid()) + "_" + tag + "_" +
         std::to_string(counter.fetch_add(1));
}

// Removes the name when the test ends, whether it passed or not.
class ShmNameGuard {
 public:
  explicit ShmNameGuard(const std::string& tag) : name_(unique_shm_name(tag)) {}
  ShmNameGuard(const ShmNameGuard&) = delete;
  ShmNameGuard& operator=(const ShmNameGuard&) = delete;
  ~ShmNameGuard() { ShmSegment::remove(name_); }
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// A spin loop's time limit: the VM is shared, so no loop may spin unbounded.
class Deadline {
 public:
  explicit Deadline(std::chrono::milliseconds budget) : end_(Clock::now() + budget) {}
  [[nodiscard]] bool expired() const { return Clock::now() >= end_; }

 private:
  Clock::time_point end_;
};

// Spin briefly, then yield: on a loaded 2-core VM the peer may be waiting for our core, and a
// pure spin would burn the rest of our time slice before it can run.
class Backoff {
 public:
  void pause() {
    if (++spins_ < 64) {
      cpu_relax();
    } else {
      spins_ = 0;
      std::this_thread::yield();
    }
  }

 private:
  int spins_ = 0;
};

struct ChildResult {
  bool timed_out = false;
  bool exited = false;
  int exit_code = -1;
  int signal = 0;
  [[nodiscard]] bool ok() const { return exited && exit_code == 0; }
  [[nodiscard]] std::string describe() const {
    if (timed_out) {
      return "child timed out and was killed";
    }
    if (exited) {
      return "child exited with code " + std::to_string(exit_code);
    }
    return "child killed by signal " + std::to_string(signal);
  }
};

// A forked child process. The child runs `body` and _exit()s with its return value (no gtest
// machinery and no atexit handlers run in the child; an exception exits with 101). The
// destructor kills and reaps a child that is still running, so no test leaves one behind.
class Child {
 public:
  explicit Child(const std::function<int()>& body) : pid_(::fork()) {
    if (pid_ == 0) {
      int code = 100;
      try {
        code = body();
      } catch (...) {
        code = 101;
      }
      ::_exit(code);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      reap(0);
    }
  }

  [[nodiscard]] bool started() const { return pid_ > 0; }
  [[nodiscard]] pid_t pid() const { return pid_; }

  // Non-blocking: true once the child has exited (its status is then kept for wait()).
  [[nodiscard]] bool exited() {
    if (running()) {
      reap(WNOHANG);
    }
    return !running();
  }

  // Waits up to `timeout`, SIGKILLing the child when it runs over.
  ChildResult wait(std::chrono::milliseconds timeout) {
    const Deadline deadline(timeout);
    while (!exited()) {
      if (deadline.expired()) {
        ::kill(pid_, SIGKILL);
        reap(0);
        result_ = ChildResult{};
        result_.timed_out = true;
        return result_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return result_;
  }

 private:
  [[nodiscard]] bool running() const { return pid_ > 0 && !reaped_; }
  void reap(int flags) {
    int status = 0;
    if (::waitpid(pid_, &status, flags) != pid_) {
      return;
    }
    reaped_ = true;
    if (WIFEXITED(status)) {
      result_.exited = true;
      result_.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      result_.signal = WTERMSIG(status);
    }
  }

  pid_t pid_;
  bool reaped_ = false;
  ChildResult result_;
};

// A 64-byte item whose content is a function of its sequence number, so a consumer can check
// both order (seq) and integrity (checksum) of every item without a reference copy.
struct Item {
  std::uint64_t seq = 0;
  std::uint64_t payload[6] = {};
  std::uint64_t checksum = 0;
};
static_assert(sizeof(Item) == 64);

// splitmix64 finaliser (Steele, Lea, Flood 2014): cheap, and every bit depends on the input.
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline std::uint64_t item_checksum(const Item& item) {
  std::uint64_t sum = mix(item.seq);
  for (std::uint64_t word : item.payload) {
    sum = mix(sum ^ word);
  }
  return sum;
}

inline Item make_item(std::uint64_t seq) {
  Item item;
  item.seq = seq;
  for (std::uint64_t i = 0; i < 6; ++i) {
    item.payload[i] = mix(seq * 8 + i);
  }
  item.checksum = item_checksum(item);
  return item;
}

inline bool item_valid(const Item& item) {
  if (item.checksum != item_checksum(item)) {
    return false;
  }
  for (std::uint64_t i = 0; i < 6; ++i) {
    if (item.payload[i] != mix(item.seq * 8 + i)) {
      return false;
    }
  }
  return true;
}

// Sanitizers slow atomics down by 5-20x; stress sizes shrink 4x so that a TSan run of the
// whole integration binary stays at a few seconds (the unscaled time: docs/figures.md).
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
inline constexpr std::uint64_t kStressScale = 4;
#else
inline constexpr std::uint64_t kStressScale = 1;
#endif

}  // namespace test_support
}  // namespace fsae::ipc
