# GPIO lines: the interface, a shared-memory simulated backend and the libgpiod v1.6 backend.
# libgpiod: the C++ bindings for lookup (libgpiodcxx) and its C library for the
# allocation-free value ioctls (gpio_gpiod.hpp says why).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FSAE_GPIOD REQUIRED IMPORTED_TARGET libgpiodcxx libgpiod)
target_sources(fsae_drivers PRIVATE
  gpio_sim.cpp
  gpio_gpiod.cpp
  gpio_params.cpp)
target_link_libraries(fsae_drivers PUBLIC PkgConfig::FSAE_GPIOD)
