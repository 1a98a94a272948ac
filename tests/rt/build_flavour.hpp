#pragma once
// What a test may expect of the build it runs in.

namespace fsae::test {

// TSan writes shadow memory on every access and maps it lazily, so the first touch of any
// address after warm-up (a histogram bucket not hit before) faults in a shadow page. Page-fault
// counts are therefore only meaningful in non-TSan builds; heap-call counts are meaningful in all.
#if defined(__SANITIZE_THREAD__)
inline constexpr bool kPageFaultsMeaningful = false;
#else
inline constexpr bool kPageFaultsMeaningful = true;
#endif

}  // namespace fsae::test
