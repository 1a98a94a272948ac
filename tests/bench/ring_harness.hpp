#pragma once
// One benchmark harness, templated over the queue, so SpscRing and boost::lockfree::spsc_queue
// run exactly the same code around their push and pop.
//
// Method after rigtorp/SPSCQueue's src/SPSCQueueBenchmark.cpp (research/realtime.md §2.1):
// - throughput: producer and consumer on two pinned CPUs; the consumer spins on pop and checks
//   that every item carries the next sequence number; items / elapsed steady_clock time.
// - round trip: two queues in ping-pong with one item in flight; elapsed / round trips.
// Threads run SCHED_OTHER (no RT priority needed to compare two queues, and a spinning FIFO
// thread would be throttled, research/realtime.md §1.6). Every spin loop polls an abort flag
// that the main thread raises after a time limit, because this is a shared VM.

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "ipc/spsc_ring.hpp"

namespace fsae::bench {

// Ring sizes. 4096 slots is the size class of our reader->RT rings: in a saturated two-thread
// run such a ring spends most of its time full or empty, where every design must read the
// other side's index on every operation. 2^20 slots reproduces rigtorp's method (a queue big
// enough that the producer rarely sees it full, SPSCQueueBenchmark.cpp uses 10 M), the regime
// in which the throughput target (rigtorp's README figures) was measured.
inline constexpr std::size_t kSmallRing = 4096;
inline constexpr std::size_t kLargeRing = std::size_t{1} << 20;

struct Payload8 {
  std::uint64_t seq;
};
struct Payload64 {
  std::uint64_t seq;
  std::uint64_t filler[7];
};
static_assert(sizeof(Payload8) == 8 && sizeof(Payload64) == 64);

// Both adapters are aligned alike, so neither queue gets a luckier cache-line placement.
template <typename T, std::size_t Capacity = kSmallRing>
struct alignas(ipc::kCacheLineBytes) OursQueue {
  static constexpr const char* kName = "ours";
  ipc::SpscRing<T, Capacity> ring;
  bool try_push(const T& item) noexcept { return ring.try_push(item); }
  bool try_pop(T& item) noexcept { return ring.try_pop(item); }
};

// Compile-time capacity: the array is inline, like ours (boost keeps one slack slot, so
// capacity<N> holds N items, as ours does).
template <typename T, std::size_t Capacity = kSmallRing>
struct alignas(ipc::kCacheLineBytes) BoostQueue {
  static constexpr const char* kName = "boost";
  boost::lockfree::spsc_queue<T, boost::lockfree::capacity<Capacity>> queue;
  bool try_push(const T& item) noexcept { return queue.push(item); }
  bool try_pop(T& item) noexcept { return queue.pop(item); }
};

using Clock = std::chrono::steady_clock;

struct RunConfig {
  int producer_cpu = 0;
  int consumer_cpu = 1;
  std::chrono::milliseconds time_limit{30000};
};

inline bool pin_current_thread(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

// Shared state of one two-thread run: a start barrier, an abort flag and a failure note.
class TwoThreadRun {
 public:
  explicit TwoThreadRun(const RunConfig& config) : config_(config) {}

  // Runs both bodies on their CPUs; returns false if the time limit hit or a check failed.
  template <typename ProducerBody, typename ConsumerBody>
  bool run(ProducerBody producer_body, ConsumerBody consumer_body) {
    std::thread consumer([&] { body(config_.consumer_cpu, consumer_body); });
    std::thread producer([&] { body(config_.producer_cpu, producer_body); });
    // Sleep, not spin, while waiting: the two measured threads need both CPUs.
    const auto deadline = Clock::now() + config_.time_limit;
    while (finished_.load() < 2 && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (finished_.load() < 2) {
      fail("time limit exceeded");
    }
    producer.join();
    consumer.join();
    return failure_.load() == nullptr;
  }

  [[nodiscard]] bool aborted() const noexcept { return abort_.load(std::memory_order_relaxed); }
  void fail(const char* why) noexcept {
    const char* expected = nullptr;
    failure_.compare_exchange_strong(expected, why);
    abort_.store(true, std::memory_order_relaxed);
  }
  [[nodiscard]] const char* failure() const noexcept { return failure_.load(); }
  [[nodiscard]] bool pinned() const noexcept { return pin_failures_.load() == 0; }

 private:
  template <typename Body>
  void body(int cpu, Body& fn) {
    if (!pin_current_thread(cpu)) {
      pin_failures_.fetch_add(1);
    }
    ready_.fetch_add(1);
    while (ready_.load() < 2 && !aborted()) {
    }
    fn();
    finished_.fetch_add(1);
  }

  RunConfig config_;
  std::atomic<int> ready_{0};
  std::atomic<int> finished_{0};
  std::atomic<int> pin_failures_{0};
  std::atomic<bool> abort_{false};
  std::atomic<const char*> failure_{nullptr};
};

struct Measurement {
  double value = 0;  // Mops/s for throughput, ns for round trips
  bool ok = false;
  bool pinned = false;
};

// (a) Two-thread throughput in million items per second.
template <typename Q, typename T>
Measurement measure_throughput(std::uint64_t items, const RunConfig& config) {
  auto owner = std::make_unique<Q>();
  Q* const queue = owner.get();  // a local copy stays in a register inside the loops
  TwoThreadRun run(config);
  Clock::time_point start;
  Clock::time_point stop;
  const bool ok = run.run(
      [&] {
        start = Clock::now();
        T item{};
        for (std::uint64_t i = 0; i < items; ++i) {
          item.seq = i;
          while (!queue->try_push(item)) {
            if (run.aborted()) {
              return;
            }
          }
        }
      },
      [&] {
        T item{};
        for (std::uint64_t i = 0; i < items; ++i) {
          while (!queue->try_pop(item)) {
            if (run.aborted()) {
              return;
            }
          }
          if (item.seq != i) {
            run.fail("consumer saw a sequence gap");
            return;
          }
        }
        stop = Clock::now();
      });
  const double seconds = std::chrono::duration<double>(stop - start).count();
  return {ok ? static_cast<double>(items) / seconds / 1e6 : 0.0, ok, run.pinned()};
}

// (b) Round-trip latency in ns: one item in flight over a ping and a pong queue.
template <typename Q, typename T>
Measurement measure_round_trip(std::uint64_t trips, const RunConfig& config) {
  auto ping_owner = std::make_unique<Q>();
  auto pong_owner = std::make_unique<Q>();
  Q* const ping = ping_owner.get();
  Q* const pong = pong_owner.get();
  TwoThreadRun run(config);
  Clock::time_point start;
  Clock::time_point stop;
  const bool ok = run.run(
      [&] {
        start = Clock::now();
        T item{};
        for (std::uint64_t i = 0; i < trips; ++i) {
          item.seq = i;
          while (!ping->try_push(item)) {
            if (run.aborted()) {
              return;
            }
          }
          while (!pong->try_pop(item)) {
            if (run.aborted()) {
              return;
            }
          }
          if (item.seq != i) {
            run.fail("round trip returned the wrong item");
            return;
          }
        }
        stop = Clock::now();
      },
      [&] {
        T item{};
        for (std::uint64_t i = 0; i < trips; ++i) {
          while (!ping->try_pop(item)) {
            if (run.aborted()) {
              return;
            }
          }
          while (!pong->try_push(item)) {
            if (run.aborted()) {
              return;
            }
          }
        }
      });
  const double ns = std::chrono::duration<double, std::nano>(stop - start).count();
  return {ok ? ns / static_cast<double>(trips) : 0.0, ok, run.pinned()};
}

// Makes `value` observable, so the compiler must materialise every byte of a copy into or out
// of the queue (the "escape" idiom from Chandler Carruth's CppCon 2015 talk "Tuning C++").
template <typename T>
inline void escape(T& value) {
  asm volatile("" : : "r"(&value) : "memory");
}

// (c) N push+pop pairs in one thread, for instruction counting under callgrind: `batch` pushes,
// then `batch` pops, until N pairs are done. batch 1 is strict alternation (every pop finds
// the ring just refilled); a larger batch is the drain pattern of the RT loop, which empties a
// ring once per cycle. The loop around the calls is identical for both queues.
template <typename Q, typename T>
std::uint64_t run_single_thread_ops(std::uint64_t n, std::uint64_t batch) {
  auto owner = std::make_unique<Q>();
  Q* const queue = owner.get();
  std::uint64_t sum = 0;
  T in{};
  T out{};
  if (batch == 1) {  // the plain alternation, without the batch bookkeeping
    for (std::uint64_t i = 0; i < n; ++i) {
      in.seq = i;
      escape(in);
      if (!queue->try_push(in) || !queue->try_pop(out)) {
        throw std::logic_error("push+pop on an empty queue failed");
      }
      escape(out);
      sum += out.seq;
    }
    return sum;
  }
  for (std::uint64_t done = 0; done < n;) {
    const std::uint64_t k = batch < n - done ? batch : n - done;
    for (std::uint64_t i = 0; i < k; ++i) {
      in.seq = done + i;
      escape(in);
      if (!queue->try_push(in)) {
        throw std::logic_error("push into a non-full queue failed");
      }
    }
    for (std::uint64_t i = 0; i < k; ++i) {
      if (!queue->try_pop(out)) {
        throw std::logic_error("pop from a non-empty queue failed");
      }
      escape(out);
      sum += out.seq;
    }
    done += k;
  }
  return sum;
}

}  // namespace fsae::bench
