# rt/: real-time thread set-up, the periodic loop and its statistics, RT-safe logging.
fsae_library(fsae_rt
  SOURCES
    alloc_guard_default.cpp
    cycle_timing.cpp
    histogram_file.cpp
    latency_histogram.cpp
    loop_params.cpp
    page_faults.cpp
    periodic_loop.cpp
    rt_log.cpp
    rt_thread.cpp
    thread_setup.cpp
  DEPS fsae::fsae_ipc fsae::fsae_config spdlog::spdlog fmt::fmt Threads::Threads)

# Heap-call counting by interposing malloc: an OBJECT library so its definitions are linked
# into the binary itself (a static archive member would only be pulled in by chance).
add_library(fsae_alloc_guard OBJECT alloc_guard.cpp)
target_include_directories(fsae_alloc_guard PUBLIC ${PROJECT_SOURCE_DIR})
fsae_strict_warnings(fsae_alloc_guard)
add_library(fsae::fsae_alloc_guard ALIAS fsae_alloc_guard)

add_subdirectory(readiness)
add_subdirectory(app)
