#include <sys/resource.h>

#include "rt/alloc_guard.hpp"

namespace fsae::rt {

PageFaults thread_page_faults() noexcept {
  rusage usage{};
  if (getrusage(RUSAGE_THREAD, &usage) != 0) return {};
  return {static_cast<std::uint64_t>(usage.ru_minflt), static_cast<std::uint64_t>(usage.ru_majflt)};
}

}  // namespace fsae::rt
