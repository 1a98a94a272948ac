# Build types beyond CMake's own: Asan (AddressSanitizer + UndefinedBehaviorSanitizer) and Tsan.
# CI builds three trees from cold on 2 cores, so their compile time is most of scripts/test's
# (issue 16 item 6); each choice below was measured on the same sample of 14 units (user+sys s):
# - ASan+UBSan compiles at -O0: instrumented -O1 code took 2.5-3.5x longer to compile (spsc_ring_test
#   13.2 s against 3.6 s, 2026-12-14), while its tests ran in 41 s (51 s at -O0).
# - UBSan without its null, alignment and vptr checks: at -O0 they put a check on every pointer
#   and reference use, and cost more compile time than ASan itself (7 units: 29.3 s with them,
#   22.3 s without, 24.1 s for ASan alone, 2026-12-21). A null dereference still faults under
#   ASan with its stack; x86-64 does not fault on misalignment and our wire and shm code copies
#   bytes with memcpy; we have a handful of virtual calls and no downcasts.
# - -g1 (line tables: sanitizer reports keep file:line; no variable info for a debugger): -11 %
#   against -g for ASan, -24 % for TSan, and far smaller binaries to link (a 207 MB test binary).
# - TSan keeps -O1, so its thread stress tests still do real work in CI time.
set(_fsae_san_common "-g1 -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS_ASAN "-O0 ${_fsae_san_common} -fsanitize=address,undefined -fno-sanitize=vptr,alignment,null -fno-sanitize-recover=undefined"
    CACHE STRING "C++ flags for the ASan+UBSan build" FORCE)
set(CMAKE_C_FLAGS_ASAN "${CMAKE_CXX_FLAGS_ASAN}" CACHE STRING "C flags for the ASan+UBSan build" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)

set(CMAKE_CXX_FLAGS_TSAN "-O1 ${_fsae_san_common} -fsanitize=thread" CACHE STRING "C++ flags for the TSan build" FORCE)
set(CMAKE_C_FLAGS_TSAN "${CMAKE_CXX_FLAGS_TSAN}" CACHE STRING "C flags for the TSan build" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_TSAN "-fsanitize=thread" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_TSAN "-fsanitize=thread" CACHE STRING "" FORCE)

# lld when installed (scripts/setup installs it): GNU ld took 3.5 s of CPU (6.3 s wall) to link
# one ASan test binary that lld links in 1.8 s (1.6 s wall), and each tree links ~90 programs.
option(FSAE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(FSAE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" FSAE_HAVE_LLD)
  if(FSAE_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

mark_as_advanced(CMAKE_CXX_FLAGS_ASAN CMAKE_C_FLAGS_ASAN CMAKE_EXE_LINKER_FLAGS_ASAN CMAKE_SHARED_LINKER_FLAGS_ASAN
                 CMAKE_CXX_FLAGS_TSAN CMAKE_C_FLAGS_TSAN CMAKE_EXE_LINKER_FLAGS_TSAN CMAKE_SHARED_LINKER_FLAGS_TSAN)

string(TOUPPER "${CMAKE_BUILD_TYPE}" FSAE_BUILD_TYPE_UPPER)
set(FSAE_SANITIZED OFF)
if(FSAE_BUILD_TYPE_UPPER STREQUAL "ASAN" OR FSAE_BUILD_TYPE_UPPER STREQUAL "TSAN")
  set(FSAE_SANITIZED ON)
endif()
