# fsae-decode: built once every protocol folder provides its decoder.
set(_fsae_decoders
  ${PROJECT_SOURCE_DIR}/drivers/nmea/nmea_decoder.cpp
  ${PROJECT_SOURCE_DIR}/drivers/xsens/xsens_decoder.cpp
  ${PROJECT_SOURCE_DIR}/drivers/ibeo/ibeo_decoder.cpp
  ${PROJECT_SOURCE_DIR}/drivers/lowlevel/lowlevel_decoder.cpp)
set(_fsae_all_decoders ON)
foreach(f ${_fsae_decoders})
  if(NOT EXISTS ${f})
    set(_fsae_all_decoders OFF)
  endif()
endforeach()
if(_fsae_all_decoders)
  fsae_executable(fsae-decode
    SOURCES fsae_decode_main.cpp
    DEPS fsae::fsae_drivers fsae::fsae_config CLI11::CLI11 nlohmann_json::nlohmann_json)
endif()
