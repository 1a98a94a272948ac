# car/: the composition layer. adapt/ (pure adapters between the parts' types), cycle/ (the one
# control cycle every runner steps) and app/ (fsae-control, the process shell around it).
add_subdirectory(adapt)
add_subdirectory(cycle)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
