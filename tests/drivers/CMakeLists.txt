# drivers/ tests, one folder per protocol or transport, each optional until it exists.
foreach(part transport nmea xsens ibeo lowlevel gpio capture decode reader)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
