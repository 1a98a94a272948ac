# ipc/: lock-free primitives for threads and processes (SpscRing, Seqlock) and POSIX
# shared-memory segments to place them in (ShmSegment, ShmObject).
include(CheckSymbolExists)
check_symbol_exists(shm_open "sys/mman.h" FSAE_SHM_OPEN_IN_LIBC)
set(_fsae_ipc_deps Threads::Threads)
if(NOT FSAE_SHM_OPEN_IN_LIBC)
  list(APPEND _fsae_ipc_deps rt)  # glibc < 2.34 keeps shm_open in librt
endif()

fsae_library(fsae_ipc
  SOURCES shm_segment.cpp
  DEPS ${_fsae_ipc_deps})
