# config/ library: parameter declarations, TOML loading and the shared CLI options.
# See config/README.md.
fsae_library(fsae_config
  SOURCES
    cli.cpp
    declare.cpp
    vehicle_geometry.cpp
    vehicle_dynamics.cpp
    loader.cpp
    print.cpp
    detail/check.cpp
    detail/lookup.cpp
    detail/text.cpp
  DEPS CLI11::CLI11
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
