#pragma once
// Layout constants and tiny helpers shared by the lock-free IPC primitives.

#include <cstddef>

namespace fsae::ipc {

// Cache-line padding for indices that two cores write. 128, not 64: Intel's spatial prefetcher
// pulls cache lines in adjacent pairs, so 64-byte padding can still false-share; 128 covers
// both (research/realtime.md §5). A fixed number rather than
// std::hardware_destructive_interference_size, whose value may change between compiler
// versions and which GCC 12 warns about (-Winterference-size): this layout is shared between
// processes that must agree on it.
inline constexpr std::size_t kCacheLineBytes = 128;

// Spin-wait hint: lets the sibling hyper-thread run and saves power while polling.
inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__) || defined(__arm__)
  asm volatile("yield" ::: "memory");
#endif
}

}  // namespace fsae::ipc

// ThreadSanitizer does not model std::atomic_thread_fence (GCC 12 rejects it under
// -fsanitize=thread with -Werror=tsan), so fence-based code has a TSan variant that uses the
// equivalent (stronger) acquire/release operations instead, which TSan does understand.
#if defined(__SANITIZE_THREAD__)
#define FSAE_IPC_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define FSAE_IPC_TSAN 1
#endif
#endif
#ifndef FSAE_IPC_TSAN
#define FSAE_IPC_TSAN 0
#endif
