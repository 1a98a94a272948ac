# Device threads and their start-up steps; DeviceReader and LowLevelWriter are header-only.
target_sources(fsae_drivers PRIVATE mtk_configure.cpp xsens_configure.cpp ibeo_configure.cpp
  reader_params.cpp reader_thread.cpp)
