# drivers/ tests, one folder per protocol or transport, each optional until it exists.
# Under TSan only the parts with threads or shared memory (tests/CMakeLists.txt says why).
set(_fsae_driver_parts transport nmea xsens ibeo lowlevel gpio capture decode reader)
if(FSAE_TSAN)
  set(_fsae_driver_parts transport gpio reader)
endif()
foreach(part ${_fsae_driver_parts})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
