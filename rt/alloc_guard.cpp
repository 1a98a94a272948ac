// Heap-call counting by interposition (see alloc_guard.hpp). Part of the fsae_alloc_guard OBJECT
// library: its objects are linked directly into a binary, so these definitions win over libc's.
#include "rt/alloc_guard.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace {
// Initial-exec TLS: bumping a counter inside malloc must never allocate, and dynamic TLS can
// (__tls_get_addr on first touch). This file is only ever linked into executables.
struct ThreadHeapCounters {
  std::uint64_t allocations;
  std::uint64_t frees;
};
thread_local constinit ThreadHeapCounters t_counters [[gnu::tls_model("initial-exec")]] = {0, 0};
std::atomic<bool> g_seen_allocation{false};

inline void count_allocation() noexcept {
  ++t_counters.allocations;
  g_seen_allocation.store(true, std::memory_order_relaxed);
}
inline void count_free(const volatile void* p) noexcept {
  if (p != nullptr) ++t_counters.frees;
}
}  // namespace

namespace fsae::rt {
HeapCalls thread_heap_calls() noexcept {
  return {t_counters.allocations, t_counters.frees};
}
bool alloc_counting_active() noexcept {
  return g_seen_allocation.load(std::memory_order_relaxed);
}
}  // namespace fsae::rt

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
// The sanitizer runtime owns malloc; interposing it would break its bookkeeping. Its allocator
// calls these hooks for every allocation and deallocation, operator new and delete included.
// Declared here because g++ 12 ships no sanitizer headers; libasan and libtsan define it.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void on_malloc(const volatile void*, std::size_t) {
  count_allocation();
}
void on_free(const volatile void* p) {
  count_free(p);
}
[[gnu::constructor]] void install_hooks() {
  __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}
}  // namespace

#else
#include <unistd.h>

// glibc exports its allocator under these names for exactly this use (forwarding wrappers),
// which avoids dlsym(RTLD_NEXT), itself an allocating call, during start-up. glibc names them,
// not our naming scheme.
extern "C" {
// NOLINTBEGIN(readability-identifier-naming)
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);
// NOLINTEND(readability-identifier-naming)

void* malloc(std::size_t size) {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  count_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) {
  count_allocation();
  return __libc_realloc(ptr, size);
}
void free(void* ptr) {
  count_free(ptr);
  __libc_free(ptr);
}
void* memalign(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  // POSIX: alignment must be a power of two multiple of sizeof(void*).
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return 22;  // EINVAL
  count_allocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void* valloc(std::size_t size) {
  count_allocation();
  return __libc_memalign(static_cast<std::size_t>(sysconf(_SC_PAGESIZE)), size);
}
}  // extern "C"
#endif
