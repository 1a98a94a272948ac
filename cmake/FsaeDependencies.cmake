# Every dependency is a Debian package installed by scripts/setup; nothing is fetched at build time.
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(benchmark REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost 1.74 REQUIRED)   # headers only: boost::lockfree is the baseline in benchmarks
find_package(Eigen3 REQUIRED NO_MODULE)
# libsodium (heartbeat MAC): Debian ships a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
