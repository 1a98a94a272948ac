// The default (inactive) heap counters. fsae_alloc_guard, when linked, provides strong
// definitions of both functions that replace these weak ones.
#include "rt/alloc_guard.hpp"

namespace fsae::rt {

[[gnu::weak]] HeapCalls thread_heap_calls() noexcept {
  return {};
}
[[gnu::weak]] bool alloc_counting_active() noexcept {
  return false;
}

}  // namespace fsae::rt
