# Build types beyond CMake's own: Asan (AddressSanitizer + UndefinedBehaviorSanitizer) and Tsan.
# ASan+UBSan compiles at -O0: instrumented -O1 code took 2.5-3.5x longer to compile (spsc_ring_test
# 13.2 s against 3.6 s, rt_log 13.1 s against 5.6 s, measured 2026-12-14) and the ASan build was
# the longest step of CI (665 s of 26 min), while its tests ran in 41 s (51 s at -O0). TSan keeps
# -O1, so its thread stress tests still do real work in CI time; -O0 there was not measured.
set(_fsae_san_common "-g -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS_ASAN "-O0 ${_fsae_san_common} -fsanitize=address,undefined -fno-sanitize-recover=undefined"
    CACHE STRING "C++ flags for the ASan+UBSan build" FORCE)
set(CMAKE_C_FLAGS_ASAN "${CMAKE_CXX_FLAGS_ASAN}" CACHE STRING "C flags for the ASan+UBSan build" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)

set(CMAKE_CXX_FLAGS_TSAN "-O1 ${_fsae_san_common} -fsanitize=thread" CACHE STRING "C++ flags for the TSan build" FORCE)
set(CMAKE_C_FLAGS_TSAN "${CMAKE_CXX_FLAGS_TSAN}" CACHE STRING "C flags for the TSan build" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_TSAN "-fsanitize=thread" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_TSAN "-fsanitize=thread" CACHE STRING "" FORCE)

mark_as_advanced(CMAKE_CXX_FLAGS_ASAN CMAKE_C_FLAGS_ASAN CMAKE_EXE_LINKER_FLAGS_ASAN CMAKE_SHARED_LINKER_FLAGS_ASAN
                 CMAKE_CXX_FLAGS_TSAN CMAKE_C_FLAGS_TSAN CMAKE_EXE_LINKER_FLAGS_TSAN CMAKE_SHARED_LINKER_FLAGS_TSAN)

string(TOUPPER "${CMAKE_BUILD_TYPE}" FSAE_BUILD_TYPE_UPPER)
set(FSAE_SANITIZED OFF)
if(FSAE_BUILD_TYPE_UPPER STREQUAL "ASAN" OR FSAE_BUILD_TYPE_UPPER STREQUAL "TSAN")
  set(FSAE_SANITIZED ON)
endif()
