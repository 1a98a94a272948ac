# Build types beyond CMake's own: Asan (AddressSanitizer + UndefinedBehaviorSanitizer) and Tsan.
# Sanitizer builds keep optimisation so that the stress tests still do real work in CI time.
set(_fsae_san_common "-O1 -g -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS_ASAN "${_fsae_san_common} -fsanitize=address,undefined -fno-sanitize-recover=undefined"
    CACHE STRING "C++ flags for the ASan+UBSan build" FORCE)
set(CMAKE_C_FLAGS_ASAN "${CMAKE_CXX_FLAGS_ASAN}" CACHE STRING "C flags for the ASan+UBSan build" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)

set(CMAKE_CXX_FLAGS_TSAN "${_fsae_san_common} -fsanitize=thread" CACHE STRING "C++ flags for the TSan build" FORCE)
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
