#pragma once
// Per-thread heap-call and page-fault counters, so a test or the loop itself can show that the
// real-time path allocates nothing and faults nothing after warm-up.
//
// Heap calls are counted by the fsae_alloc_guard object library: linked into a binary it
// interposes malloc, calloc, realloc, free and the aligned forms (glibc >= 2.34 removed the
// malloc hooks, research/realtime.md §4.1), or, in sanitizer builds where the sanitizer owns
// malloc, registers the sanitizer's allocation hooks instead (gcc 12's TSan runs no hooks for
// posix_memalign and aligned_alloc, so TSan builds miss those). Without it, counting is
// inactive and alloc_counting_active() says so.

#include <cstdint>

namespace fsae::rt {

struct HeapCalls {
  std::uint64_t allocations = 0;  // malloc, calloc, realloc, aligned forms, operator new
  std::uint64_t frees = 0;        // free of a non-null pointer, operator delete
  [[nodiscard]] std::uint64_t total() const noexcept { return allocations + frees; }
};

struct PageFaults {
  std::uint64_t minor = 0;
  std::uint64_t major = 0;
  [[nodiscard]] std::uint64_t total() const noexcept { return minor + major; }
};

// The calling thread's heap calls since it started. Allocation-free, no syscall.
[[nodiscard]] HeapCalls thread_heap_calls() noexcept;

// True when the counting interposer is linked in and has seen an allocation of this process.
[[nodiscard]] bool alloc_counting_active() noexcept;

// The calling thread's page faults so far: getrusage(RUSAGE_THREAD), one non-sleeping syscall.
[[nodiscard]] PageFaults thread_page_faults() noexcept;

inline HeapCalls operator-(const HeapCalls& a, const HeapCalls& b) noexcept {
  return {a.allocations - b.allocations, a.frees - b.frees};
}
inline PageFaults operator-(const PageFaults& a, const PageFaults& b) noexcept {
  return {a.minor - b.minor, a.major - b.major};
}

}  // namespace fsae::rt
