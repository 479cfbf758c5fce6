# Programs that generate shipped assets (their output is committed, so nothing has to be generated to drive).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/trackgen/CMakeLists.txt)
  add_subdirectory(trackgen)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cargen/CMakeLists.txt)
  add_subdirectory(cargen)
endif()
