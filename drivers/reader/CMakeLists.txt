# Device threads and their start-up steps; DeviceReader and LowLevelWriter are header-only.
# The writer takes the loop's msg::ActuatorCommand, so drivers see the contracts (msg/ depends
# on nothing).
target_sources(fsae_drivers PRIVATE mtk_configure.cpp xsens_configure.cpp ibeo_configure.cpp
  reader_params.cpp reader_thread.cpp link_params.cpp)
target_link_libraries(fsae_drivers PUBLIC fsae::fsae_msg)
