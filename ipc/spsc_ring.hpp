#pragma once
// Wait-free single-producer single-consumer ring, usable between threads or between processes.
//
// Design sources (research/realtime.md §2):
// - rigtorp/SPSCQueue: each side keeps a cached copy of the other side's index and reloads it
//   (acquire) only when the ring looks full or empty, so in steady state the two cores do not
//   bounce each other's index cache lines on every operation (§2.1).
// - Linux kfifo: power-of-two capacity and free-running counters; used = write - read, so no
//   slack slot is needed and exactly Capacity items fit (§2.6). 64-bit counters never wrap in
//   practice (2^64 items at 1e9 items/s is 584 years).
// - liblsl PR #91 / uORB: when full, the producer drops the NEWEST item and counts it; it never
//   pops, because a producer that pops becomes a second consumer and breaks SPSC (§2.2, §3.4).
// - rigtorp issue #33: to live in shared memory the object must hold no pointers; slots are
//   therefore an inline array with a compile-time capacity (§2.1).
//
// Thread contract: exactly one thread (or process) calls try_push and exactly one calls
// try_pop. drops(), size_approx() and capacity() may be called from anywhere.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "ipc/layout.hpp"

namespace fsae::ipc {

template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>,
                "SpscRing copies items with plain assignment and may share them across "
                "processes: T must be trivially copyable");
  static_assert(std::is_default_constructible_v<T>, "the slot array is value-initialised");
  static_assert(Capacity >= 1 && (Capacity & (Capacity - 1)) == 0,
                "Capacity must be a power of two so that slot = index & mask");
  static_assert(Capacity <= (std::size_t{1} << 40), "Capacity is unreasonably large");
  static_assert(std::atomic<std::uint64_t>::is_always_lock_free,
                "indices must be lock-free atomics to work across processes (a lock-based "
                "atomic would keep its lock in process-local memory)");

 public:
  // Bump when the in-memory layout changes, so ShmObject refuses to attach across versions.
  static constexpr std::uint32_t kLayoutVersion = 1;
  using value_type = T;

  SpscRing() noexcept {
    // Here rather than at class scope because the class is complete only inside member bodies.
    static_assert(std::is_standard_layout_v<SpscRing>, "shared-memory layout must be standard");
    static_assert(std::is_trivially_destructible_v<SpscRing>,
                  "no destructor runs for an object abandoned in shared memory");
    static_assert(alignof(SpscRing) >= kCacheLineBytes);
    static_assert(sizeof(SpscRing) % kCacheLineBytes == 0,
                  "size is padded so a neighbouring object cannot share the last slot's line");
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // Producer only. Returns false (and counts one drop) when the ring is full; the refused item
  // is the one dropped, items already queued are untouched.
  [[nodiscard]] bool try_push(const T& item) noexcept {
    return try_push_with([&item](T& slot) noexcept { slot = item; });
  }

  // Producer only. Like try_push, but `fill(T& slot)` writes the item straight into its slot,
  // so a large T (an 80 kB lidar scan) is never copied onto the producer's stack first. `fill`
  // runs only when there is room and must not throw.
  template <class Fill>
  [[nodiscard]] bool try_push_with(Fill&& fill) noexcept {
    const std::uint64_t write = producer_.write_index.load(std::memory_order_relaxed);
    if (write == producer_.write_limit) {
      // Looks full: refresh from the consumer's index. Acquire pairs with the consumer's
      // release in try_pop, so its read of the slot we are about to reuse is finished.
      producer_.write_limit = consumer_.read_index.load(std::memory_order_acquire) + Capacity;
      if (write == producer_.write_limit) {
        // Single writer: a load+store avoids a locked read-modify-write on the drop path.
        drops_.store(drops_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return false;
      }
    }
    fill(slots_[write & kMask]);
    producer_.write_index.store(write + 1, std::memory_order_release);  // publishes the slot
    return true;
  }

  // Consumer only. Returns false when the ring is empty; `out` is then unchanged.
  [[nodiscard]] bool try_pop(T& out) noexcept {
    const std::uint64_t read = consumer_.read_index.load(std::memory_order_relaxed);
    if (read == consumer_.write_index_cache) {
      // Looks empty: refresh. Acquire pairs with the producer's release in try_push.
      consumer_.write_index_cache = producer_.write_index.load(std::memory_order_acquire);
      if (read == consumer_.write_index_cache) {
        return false;
      }
    }
    out = slots_[read & kMask];
    consumer_.read_index.store(read + 1, std::memory_order_release);  // frees the slot
    return true;
  }

  // Items queued at some instant during the call; exact when both sides are idle.
  [[nodiscard]] std::size_t size_approx() const noexcept {
    // Read index first: the write index only grows, so write >= read holds for these values.
    const std::uint64_t read = consumer_.read_index.load(std::memory_order_acquire);
    const std::uint64_t write = producer_.write_index.load(std::memory_order_acquire);
    const std::uint64_t used = write - read;
    return used > Capacity ? Capacity : static_cast<std::size_t>(used);
  }

  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return Capacity; }

  // Pushes refused because the ring was full, since construction. Any thread or process.
  [[nodiscard]] std::uint64_t drops() const noexcept {
    return drops_.load(std::memory_order_relaxed);
  }

  // Items ever accepted by try_push; with drops() this lets a monitor compute a loss rate.
  [[nodiscard]] std::uint64_t pushed() const noexcept {
    return producer_.write_index.load(std::memory_order_relaxed);
  }

 private:
  static constexpr std::uint64_t kMask = Capacity - 1;

  // Each side's own index shares a line with that side's private cache of the other index:
  // the line is written by one core only. The other core reads it only on a cache miss of its
  // own copy (full/empty), which is exactly when it needs the fresh value.
  struct alignas(kCacheLineBytes) ProducerSide {
    std::atomic<std::uint64_t> write_index{0};
    // Producer-private: the consumer's read index as last seen, plus Capacity. Kept as the
    // first index that would not fit (write <= write_limit always), so the fast path is one
    // comparison.
    std::uint64_t write_limit{Capacity};
  };
  struct alignas(kCacheLineBytes) ConsumerSide {
    std::atomic<std::uint64_t> read_index{0};
    std::uint64_t write_index_cache{0};  // consumer-private
  };

  ProducerSide producer_;
  ConsumerSide consumer_;
  // Own line: monitors polling drops() must not steal the producer's hot line.
  alignas(kCacheLineBytes) std::atomic<std::uint64_t> drops_{0};
  alignas(kCacheLineBytes) T slots_[Capacity]{};
};

}  // namespace fsae::ipc
