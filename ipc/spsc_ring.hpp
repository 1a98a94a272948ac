#pragma once
// Wait-free single-producer single-consumer ring, usable between threads or between processes.
//
// Design sources (research/realtime.md §2, except the FastForward paper and Vyukov's queue):
// - rigtorp/SPSCQueue: the producer keeps a cached copy of the consumer's index and reloads it
//   (acquire) only when the ring looks full, so in steady state it never reads the line the
//   consumer writes on every pop (§2.1).
// - FastForward (Giacomoni et al., PPoPP 2008) and Vyukov's bounded queue: the consumer learns
//   that an item is ready from a stamp inside the item's own slot, not from the producer's
//   index. The slot's line has to reach the consumer's core anyway, so an item costs one line
//   transfer rather than two. A cached copy of the producer's index (rigtorp's consumer side,
//   this ring's first layout) saves nothing when the consumer keeps up: the ring is then empty
//   at every pop, so the cache is stale every time. The stamp bought the throughput
//   target over boost::lockfree::spsc_queue at the price of 8 bytes a slot and a few
//   instructions a pair: the figures (scripts/bench-ring) are in docs/figures.md.
// - Linux kfifo: power-of-two capacity and free-running counters; used = write - read, so no
//   slack slot is needed and exactly Capacity items fit (§2.6). 64-bit counters never wrap in
//   practice (2^64 items at 1e9 items/s is 584 years), so a slot's stamp never repeats either.
// - liblsl PR #91 / uORB: when full, the producer drops the NEWEST item and counts it; it never
//   pops, because a producer that pops becomes a second consumer and breaks SPSC (§2.2, §3.4).
// - rigtorp issue #33: to live in shared memory the object must hold no pointers; slots are
//   therefore an inline array with a compile-time capacity (§2.1).
//
// Thread contract: exactly one thread (or process) calls try_push and exactly one calls
// try_pop. drops(), size_approx(), pushed() and capacity() may be called from anywhere.

#include <algorithm>
#include <atomic>
#include <bit>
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
  static constexpr std::uint32_t kLayoutVersion = 2;  // 2: per-slot stamps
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
    if (write == producer_.write_limit) [[unlikely]] {
      // Looks full: refresh from the consumer's index. Acquire pairs with the consumer's
      // release in try_pop, so its read of the slot we are about to reuse is finished.
      producer_.write_limit = consumer_.read_index.load(std::memory_order_acquire) + Capacity;
      if (write == producer_.write_limit) {
        // Single writer: a load+store avoids a locked read-modify-write on the drop path.
        drops_.store(drops_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return false;
      }
    }
    // `next` before the slot's address: so written, GCC 12 forms it with one lea instead of
    // a mov and an add (two instructions fewer per push+pop, callgrind).
    const std::uint64_t next = write + 1;
    Slot& slot = slots_[write & kMask];
    fill(slot.item);
    slot.stamp.store(next, std::memory_order_release);  // publishes the item
    // The index after the stamp: nobody reads it on the fast path (only monitors do), so its
    // line stays in this core's cache. Stored between the item and the stamp it halved the
    // throughput of 8-byte items (scripts/bench-ring): the two stores to the slot's line then
    // no longer follow each other.
    producer_.write_index.store(next, std::memory_order_release);
    return true;
  }

  // Consumer only. Returns false when the ring is empty; `out` is then unchanged.
  [[nodiscard]] bool try_pop(T& out) noexcept {
    const std::uint64_t read = consumer_.read_index.load(std::memory_order_relaxed);
    const std::uint64_t next = read + 1;
    const Slot& slot = slots_[read & kMask];
    // Acquire pairs with the producer's release of the stamp: the item is complete. A stamp of
    // an earlier lap (read + 1 - k * Capacity) or 0 (never written) means not yet.
    if (slot.stamp.load(std::memory_order_acquire) != next) {
      return false;
    }
    out = slot.item;
    consumer_.read_index.store(next, std::memory_order_release);  // frees the slot
    return true;
  }

  // Items queued at some instant during the call; exact when both sides are idle. Any thread.
  [[nodiscard]] std::size_t size_approx() const noexcept {
    // A caller preempted between its two loads would pair an old read index with a newer
    // write index and see items that were never queued together. So the read index is loaded
    // on both sides of the write index: if it did not move, the pair held at one instant.
    for (int attempt = 0; attempt < 4; ++attempt) {
      const std::uint64_t read = consumer_.read_index.load(std::memory_order_acquire);
      const std::uint64_t write = producer_.write_index.load(std::memory_order_acquire);
      if (consumer_.read_index.load(std::memory_order_acquire) == read) {
        return queued(write, read);
      }
    }
    // The consumer kept moving: the write index first, then the read index, is a lower bound.
    const std::uint64_t write = producer_.write_index.load(std::memory_order_acquire);
    return queued(write, consumer_.read_index.load(std::memory_order_acquire));
  }

  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return Capacity; }

  // Pushes refused because the ring was full, since construction. Any thread or process.
  [[nodiscard]] std::uint64_t drops() const noexcept {
    return drops_.load(std::memory_order_relaxed);
  }

  // Items ever accepted by try_push (the last one may be counted a moment after a consumer
  // has taken it); with drops() this lets a monitor compute a loss rate.
  [[nodiscard]] std::uint64_t pushed() const noexcept {
    return producer_.write_index.load(std::memory_order_relaxed);
  }

 private:
  static constexpr std::uint64_t kMask = Capacity - 1;

  // The consumer may take an item between the producer's stamp and its index store, so for a
  // moment read can be one ahead of write: that is an empty ring, not a wrapped-around one.
  static std::size_t queued(std::uint64_t write, std::uint64_t read) noexcept {
    return write <= read
               ? 0
               : static_cast<std::size_t>(std::min<std::uint64_t>(write - read, Capacity));
  }

  // A slot is the item and the stamp that publishes it: index + 1 of the item last written
  // here, 0 before the first. Slots up to a cache line are aligned to the next power of two so
  // that none straddles a line, and still pack several to a line (which is what makes small
  // items cheap); larger slots are padded to whole lines so that no two share one (straddling
  // slots ran slower: docs/figures.md).
  static constexpr std::size_t kSlotBytes = sizeof(std::atomic<std::uint64_t>) + sizeof(T);
  static constexpr std::size_t kSlotAlign = std::max(
      alignof(T), kSlotBytes >= kCacheLineBytes ? kCacheLineBytes : std::bit_ceil(kSlotBytes));
  struct alignas(kSlotAlign) Slot {
    std::atomic<std::uint64_t> stamp{0};
    T item{};
  };

  // Each index has a line of its own side: the line is written by one core only. The
  // producer's index is read only by monitors (pushed, size_approx); the consumer's by the
  // producer, and only when its cached copy says the ring is full, which is exactly when it
  // needs the fresh value.
  struct alignas(kCacheLineBytes) ProducerSide {
    std::atomic<std::uint64_t> write_index{0};
    // Producer-private: the consumer's read index as last seen, plus Capacity. Kept as the
    // first index that would not fit (write <= write_limit always), so the fast path is one
    // comparison.
    std::uint64_t write_limit{Capacity};
  };
  struct alignas(kCacheLineBytes) ConsumerSide {
    std::atomic<std::uint64_t> read_index{0};
  };

  // The slots first: at offset 0 a slot's address is this + index * sizeof(Slot), one
  // instruction fewer on each side than with an offset to add (callgrind, scripts/bench-ring).
  alignas(kCacheLineBytes) Slot slots_[Capacity]{};
  ProducerSide producer_;
  ConsumerSide consumer_;
  // Own line: monitors polling drops() must not steal the producer's hot line.
  alignas(kCacheLineBytes) std::atomic<std::uint64_t> drops_{0};
};

}  // namespace fsae::ipc
