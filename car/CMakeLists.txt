# car/: the composition of the parts into the car (issue 13): adapt/ (pure adapters between
# parts), cycle/ (the one control cycle) and app/ (fsae-control, the process's I/O shell).
# Each folder is optional until it exists.
foreach(part adapt cycle app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
