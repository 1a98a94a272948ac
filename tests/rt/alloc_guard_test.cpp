#include "rt/alloc_guard.hpp"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <thread>
#include <vector>

namespace fsae::rt {
namespace {

// Keeps the optimiser from removing an allocation whose result is unused (osrf issue #14).
void* volatile g_sink = nullptr;

TEST(AllocGuard, IsActiveWhenLinked) {
  EXPECT_TRUE(alloc_counting_active());
}

TEST(AllocGuard, CountsMallocAndFree) {
  const HeapCalls before = thread_heap_calls();
  void* p = std::malloc(64);
  g_sink = p;
  std::free(p);
  const HeapCalls d = thread_heap_calls() - before;
  EXPECT_EQ(d.allocations, 1U);
  EXPECT_EQ(d.frees, 1U);
}

TEST(AllocGuard, CountsNewAndAlignedNew) {
  struct alignas(128) Wide {
    char bytes[128];
  };
  const HeapCalls before = thread_heap_calls();
  auto* a = new int(3);
  g_sink = a;
  delete a;
  auto* w = new Wide();
  g_sink = w;
  delete w;
  const HeapCalls d = thread_heap_calls() - before;
  EXPECT_EQ(d.allocations, 2U) << "operator new and the align_val_t form both count";
  EXPECT_EQ(d.frees, 2U);
}

TEST(AllocGuard, CountsCallocReallocPosixMemalign) {
  const HeapCalls before = thread_heap_calls();
  void* c = std::calloc(4, 16);
  c = std::realloc(c, 256);
  g_sink = c;
  std::free(c);
  void* m = nullptr;
  ASSERT_EQ(posix_memalign(&m, 64, 100), 0);
  g_sink = m;
  std::free(m);
  // gcc 12's TSan runtime does not run the allocation hooks for aligned C allocations
  // (posix_memalign, aligned_alloc; checked 2026-12-14), so TSan builds see one fewer.
#if defined(__SANITIZE_THREAD__)
  constexpr std::uint64_t kAlignedCallsSeen = 0;
#else
  constexpr std::uint64_t kAlignedCallsSeen = 1;
#endif
  EXPECT_EQ((thread_heap_calls() - before).allocations, 2U + kAlignedCallsSeen);
}

TEST(AllocGuard, CountsPerThread) {
  const HeapCalls before = thread_heap_calls();
  std::thread t([] {
    std::vector<int> v(1000, 1);
    g_sink = v.data();
  });
  t.join();
  // Creating and joining the thread may allocate here; the vector inside it must not count here.
  const HeapCalls mine = thread_heap_calls() - before;
  HeapCalls theirs;
  std::thread u([&] {
    const HeapCalls b = thread_heap_calls();
    std::vector<int> v(1000, 1);
    g_sink = v.data();
    theirs = thread_heap_calls() - b;
  });
  u.join();
  EXPECT_EQ(theirs.allocations, 1U);
  EXPECT_LT(mine.allocations, 10U);
}

TEST(AllocGuard, NonAllocatingCodeCountsZero) {
  std::vector<int> v(1000, 0);
  const HeapCalls before = thread_heap_calls();
  for (int i = 0; i < 1000; ++i) v[static_cast<std::size_t>(i)] += i;
  g_sink = v.data();
  EXPECT_EQ((thread_heap_calls() - before).total(), 0U);
}

TEST(PageFaults, FreshPagesFaultAndTouchedPagesDoNot) {
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  constexpr std::size_t kPages = 64;
  void* mem =
      mmap(nullptr, kPages * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(mem, MAP_FAILED);
  auto* bytes = static_cast<volatile unsigned char*>(mem);
  const PageFaults before = thread_page_faults();
  for (std::size_t i = 0; i < kPages; ++i) bytes[i * page] = 1;
  const PageFaults first = thread_page_faults() - before;
  EXPECT_GE(first.minor, kPages / 2) << "touching fresh anonymous pages must fault";
  const PageFaults before2 = thread_page_faults();
  for (std::size_t i = 0; i < kPages; ++i) bytes[i * page] = 2;
  EXPECT_EQ((thread_page_faults() - before2).total(), 0U);
  munmap(mem, kPages * page);
}

}  // namespace
}  // namespace fsae::rt
