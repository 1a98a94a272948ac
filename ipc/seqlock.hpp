#pragma once
// Single-writer latest-value cell (seqlock), usable between threads or between processes.
//
// Why not the classic seqlock (rigtorp/Seqlock): it copies T with plain loads while the writer
// may be storing, which is a data race (undefined behaviour) in the C++ memory model; its
// maintainer points to Boehm for that (rigtorp/Seqlock issue #6, research/realtime.md §2.8).
// This follows H.-J. Boehm, "Can seqlocks get along with programming language memory
// models?" (MSPC 2012, HPL-2012-68): the payload is stored as std::atomic<uint64_t> words
// accessed with relaxed operations, and fences order them against the sequence counter:
//   writer: seq = odd (relaxed); release fence; words (relaxed); seq = even (release)
//   reader: s0 = seq (acquire); words (relaxed); acquire fence; s1 = seq (relaxed); ok if
//           s0 == s1 and even.
// If the reader saw any word of a store, the writer's release fence synchronises with the
// reader's acquire fence, so the re-read sees that store's odd value (or later): a torn copy
// is always detected. There are no locks, so a writer that dies mid-store cannot block
// anyone: it leaves an odd sequence, and try_load gives up after a bounded number of attempts
// (iceoryx's lesson on locks in shared memory, research/realtime.md §2.9).
//
// Thread contract: one writer thread/process calls store(); any number of readers.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "ipc/layout.hpp"

namespace fsae::ipc {

namespace test {
struct SeqlockAccess;  // lets tests fake a writer that died mid-store
}

template <typename T>
class Seqlock {
  static_assert(std::is_trivially_copyable_v<T>, "T is copied word by word: trivially copyable");
  static_assert(std::is_default_constructible_v<T>);
  static_assert(std::atomic<std::uint64_t>::is_always_lock_free,
                "payload words must be lock-free atomics to work across processes");

 public:
  // Bump when the in-memory layout changes, so ShmObject refuses to attach across versions.
  static constexpr std::uint32_t kLayoutVersion = 1;
  // A store takes a few dozen instructions, so an honest writer finishes well inside this many
  // attempts unless it is preempted mid-store; then the reader keeps its previous value.
  static constexpr std::uint32_t kDefaultMaxAttempts = 256;
  using value_type = T;

  Seqlock() noexcept {
    static_assert(std::is_standard_layout_v<Seqlock>, "shared-memory layout must be standard");
    static_assert(std::is_trivially_destructible_v<Seqlock>);
    static_assert(sizeof(Seqlock) % kCacheLineBytes == 0, "padded against false sharing");
  }
  Seqlock(const Seqlock&) = delete;
  Seqlock& operator=(const Seqlock&) = delete;

  // Writer only. Wait-free: a fixed number of stores.
  void store(const T& value) noexcept {
    std::uint64_t buf[kWords]{};
    std::memcpy(buf, &value, sizeof(T));
    // (s + 1) | 1 is the next odd value from either parity: a writer restarted after a crash
    // mid-store (odd) still moves the sequence forward instead of back to even.
    const std::uint64_t begin = (seq_.load(std::memory_order_relaxed) + 1) | 1;
    seq_.store(begin, std::memory_order_relaxed);
#if FSAE_IPC_TSAN
    for (std::size_t i = 0; i < kWords; ++i) {
      words_[i].store(buf[i], std::memory_order_release);
    }
#else
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) {
      words_[i].store(buf[i], std::memory_order_relaxed);
    }
#endif
    seq_.store(begin + 1, std::memory_order_release);
  }

  // Copies the latest complete value into `out` and returns true. Returns false, leaving `out`
  // unchanged, if nothing was ever stored, or if no consistent copy was obtained within
  // max_attempts (writer busy, preempted or dead mid-store). Never blocks beyond that bound.
  // `sequence` receives the even sequence number of the copy (2 per store since creation), so
  // a reader can tell a fresh value from one it has already seen.
  [[nodiscard]] bool try_load(T& out, std::uint64_t& sequence,
                              std::uint32_t max_attempts = kDefaultMaxAttempts) const noexcept {
    std::uint64_t buf[kWords];
    for (std::uint32_t attempt = 0; attempt < max_attempts; ++attempt) {
      const std::uint64_t s0 = seq_.load(std::memory_order_acquire);
      if (s0 == 0) {
        return false;  // never written: there is no value to hand out
      }
      if ((s0 & 1) == 0) {
#if FSAE_IPC_TSAN
        for (std::size_t i = 0; i < kWords; ++i) {
          buf[i] = words_[i].load(std::memory_order_acquire);
        }
#else
        for (std::size_t i = 0; i < kWords; ++i) {
          buf[i] = words_[i].load(std::memory_order_relaxed);
        }
        std::atomic_thread_fence(std::memory_order_acquire);
#endif
        if (seq_.load(std::memory_order_relaxed) == s0) {
          std::memcpy(&out, buf, sizeof(T));
          sequence = s0;
          return true;
        }
      }
      cpu_relax();
    }
    return false;
  }

  [[nodiscard]] bool try_load(T& out) const noexcept {
    std::uint64_t sequence = 0;
    return try_load(out, sequence);
  }

  // Raw sequence: 0 = never written, odd = a store is in progress (or its writer died),
  // even = 2 x completed stores.
  [[nodiscard]] std::uint64_t sequence() const noexcept {
    return seq_.load(std::memory_order_acquire);
  }
  [[nodiscard]] bool never_written() const noexcept {
    return sequence() == 0;
  }

 private:
  friend struct test::SeqlockAccess;
  static constexpr std::size_t kWords =
      (sizeof(T) + sizeof(std::uint64_t) - 1) / sizeof(std::uint64_t);

  // Sequence and payload share lines on purpose: a reader needs both, and only one side writes.
  alignas(kCacheLineBytes) std::atomic<std::uint64_t> seq_{0};
  std::atomic<std::uint64_t> words_[kWords]{};
};

}  // namespace fsae::ipc
